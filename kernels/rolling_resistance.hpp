// Rolling resistance, the elastic-plastic spring-dashpot type ("type C") of
// Ai, Chen, Rotter and Ooi (2011, Powder Technology 206:269-282), after
// Iwashita and Oda (1998): a rolling spring of stiffness kr = 2.25 kn mu_r^2 R*^2
// loaded by the relative rolling rotation, its couple capped at the plastic
// limit mu_r R* Fn. Twisting about the normal is left free. The viscous part of
// type C is left out: the spring is stiff next to the contact's other springs
// only for mu_r near 1, and the plastic cap is what dissipates in a flowing heap.
#pragma once

#include "kernels/contact_law.hpp"

namespace regolith {

/// Updates the rolling spring in `h` and returns the couple on i.
inline Vec3 rolling_resistance_couple(const ContactGeometry& g, const PairKinematics& k, const ContactParams& p,
                                      double dt, ContactHistory& h, double normal_force) {
  const Vec3& n = g.normal;
  const double r = g.effective_radius;
  const double kr = 2.25 * p.kn * p.rolling_friction * p.rolling_friction * r * r;
  // omega_j - omega_i without its twist component: i rolling on j at -w_roll.
  const Vec3 w = k.relative_angular_velocity;
  const Vec3 w_roll = w - w.dot(n) * n;
  Vec3 m = rotate_into_plane(h.rolling_torque, n) + kr * dt * w_roll;
  const double m_max = p.rolling_friction * r * std::max(normal_force, 0.0);
  const double m_len = m.norm();
  if (m_len > m_max) m = m_len > 0.0 ? Vec3(m * (m_max / m_len)) : Vec3(Vec3::Zero());
  h.rolling_torque = m;
  return m;
}

}  // namespace regolith
