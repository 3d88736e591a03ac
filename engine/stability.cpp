#include "engine/stability.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace regolith {

double oscillator_time_step_limit(double stiffness, double damping, double mass) {
  if (stiffness <= 0.0 && damping <= 0.0) return std::numeric_limits<double>::infinity();
  if (stiffness <= 0.0) return 2.0 * mass / damping;
  const double omega = std::sqrt(stiffness / mass);
  const double zeta = damping / (2.0 * std::sqrt(stiffness * mass));
  return 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

StabilityLimit time_step_limit(std::span<const ClumpTemplate> templates, const ContactParams& contact) {
  StabilityLimit best{std::numeric_limits<double>::infinity(), "no elements"};
  for (std::size_t t = 0; t < templates.size(); ++t) {
    const ClumpTemplate& tpl = templates[t];
    const double i_min = tpl.inertia.minCoeff();
    for (std::size_t e = 0; e < tpl.size(); ++e) {
      const double lever_normal = tpl.offsets[e].norm();
      const double lever_tangential = lever_normal + tpl.radii[e];
      // Mass a force at the element moves, translation plus rotation; halved for
      // a contact with an identical element.
      const double m_normal = 0.5 / (1.0 / tpl.mass + lever_normal * lever_normal / i_min);
      const double m_tangential = 0.5 / (1.0 / tpl.mass + lever_tangential * lever_tangential / i_min);
      const double normal = oscillator_time_step_limit(contact.kn, contact.cn, m_normal);
      const double tangential = oscillator_time_step_limit(contact.kt, contact.ct, m_tangential);
      const bool tangential_limits = tangential < normal;
      const double limit = std::min(normal, tangential);
      if (limit < best.time_step) {
        std::ostringstream why;
        why << (tangential_limits ? "tangential spring-dashpot (kt, ct) on the rotation of"
                                  : "normal spring-dashpot (kn, cn) on")
            << " sphere " << e << " of clump template " << t << " (radius " << tpl.radii[e] << " m, clump mass "
            << tpl.mass << " kg)";
        best = {limit, why.str()};
      }
    }
  }
  return best;
}

}  // namespace regolith
