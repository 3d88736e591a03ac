// Contact models: what one contact does, given its geometry and the relative
// velocity of the touching surfaces. A model is a small struct with a nested
// Params, a name, and one call operator of the fixed signature below; it sees
// neither threads nor containers, so the same model runs in the pair pass, the
// wall pass and a unit test unchanged. Models are chosen by name in
// kernels/contact_models.hpp.
#pragma once

#include "engine/types.hpp"

#include <cmath>

namespace regolith {

/// Geometry of one touching pair. `normal` is the unit vector from the centre of
/// element i to the centre of j (or to the wall); `overlap` > 0.
struct ContactGeometry {
  Vec3 normal;
  double overlap;
};

/// Velocity of j's surface point at the contact relative to i's.
struct PairKinematics {
  Vec3 relative_velocity;
};

/// Per-contact state carried from step to step. The tangential spring is the
/// accumulated tangential displacement (metres), kept in the contact plane.
struct ContactHistory {
  Vec3 tangential_spring = Vec3::Zero();
};

/// What a model returns: the force on i (j gets the opposite) and any extra
/// couple on i beyond the moment of that force about i's centre (zero for the
/// linear law; rolling resistance will use it).
struct ContactForce {
  Vec3 force_on_i;
  Vec3 couple_on_i = Vec3::Zero();
};

/// The paper's contact law (Table 3): linear spring and dashpot in the normal
/// direction; incremental linear spring and dashpot in the tangential direction,
/// rotated with the contact plane and capped by Coulomb friction. Damping
/// coefficients are absolute (kg/s), as in the paper.
struct LinearSpringDashpot {
  struct Params {
    double kn = 10.0;          // N/m
    double kt = 2.5;           // N/m
    double cn = 1.0e-5;        // kg/s
    double ct = 0.5e-5;        // kg/s
    double friction = 0.5095;  // Coulomb coefficient, tan(27 deg)
  };
  static constexpr const char* name = "linear";

  ContactForce operator()(const ContactGeometry& g, const PairKinematics& k, const Params& p, double dt,
                          ContactHistory& h) const {
    const Vec3& n = g.normal;
    const double vn = k.relative_velocity.dot(n);  // > 0: separating
    const Vec3 vt = k.relative_velocity - vn * n;

    // Positive = repulsive. Not clamped at zero: the linear dashpot then gives
    // exactly the restitution of the paper's Eq. 2.
    const double fn = p.kn * g.overlap - p.cn * vn;

    // Keep the spring in the current contact plane, preserving its length, so
    // a rotating contact neither loses nor gains stored tangential energy.
    Vec3 s = h.tangential_spring;
    const double s_len = s.norm();
    if (s_len > 0.0) {
      s -= s.dot(n) * n;
      const double in_plane = s.norm();
      s = in_plane > 0.0 ? Vec3(s * (s_len / in_plane)) : Vec3(Vec3::Zero());
    }
    s += vt * dt;

    Vec3 ft = p.kt * s + p.ct * vt;
    const double ft_max = p.friction * std::max(fn, 0.0);
    const double ft_len = ft.norm();
    if (ft_len > ft_max) {
      // Sliding: cap at mu*Fn and shorten the spring to match the capped force.
      ft = ft_len > 0.0 ? Vec3(ft * (ft_max / ft_len)) : Vec3(Vec3::Zero());
      // With kt = 0 (a purely viscous law) there is no spring to shorten.
      s = p.kt > 0.0 ? Vec3((ft - p.ct * vt) / p.kt) : Vec3(Vec3::Zero());
    }
    h.tangential_spring = s;
    return {-fn * n + ft, Vec3::Zero()};
  }
};

}  // namespace regolith
