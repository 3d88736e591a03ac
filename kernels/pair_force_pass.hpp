// The pair pass: data-parallel over candidate pairs, each pair's force and
// torques written to its own slot (no atomics, no locks), for any contact model.
#pragma once

#include "engine/contact_store.hpp"
#include "engine/parallel.hpp"
#include "kernels/body_view.hpp"

#include <cmath>
#include <stdexcept>

namespace regolith {

/// Models whose pairs can exert a force while apart declare `acts_apart = true`,
/// an `apart_reach(geometry, params)` beyond which they cannot, and an
/// `apart(gap, geometry, kinematics, params)` returning the force on i.
template <class Model>
concept ActsApart = requires {
  requires Model::acts_apart;
};

/// Pairs [begin, end). Flattened: the contact model and Eigen's small vector
/// operations are inlined into the loop (GCC otherwise keeps the model out of line).
template <class Model>
[[gnu::flatten]] void pair_force_range(std::size_t begin, std::size_t end, const BodyView& body,
                                       const typename Model::Params& params, double dt, ContactStore& contacts) {
  const Model model{};
  constexpr bool kRolling = Model::keeps_rolling_torque;
  const HistoryColumns history{contacts.tangential_spring, contacts.rolling_torque};
  {
    for (std::size_t p = begin; p < end; ++p) {
      const ElementId i = contacts.first[p];
      const ElementId j = contacts.second[p];
      const Vec3 xi = body.element_position[i];
      const Vec3 xj = body.element_position[j] + contacts.image_offset(p);
      const Vec3 d = xj - xi;
      const double ri = body.element_radius[i];
      const double rj = body.element_radius[j];
      const double touch = ri + rj;
      const double dist2 = d.squaredNorm();
      if (dist2 >= touch * touch) {
        // Apart: the contact is over and its tangential spring released.
        history.store<kRolling>(p, ContactHistory{});
        contacts.force_on_first[p].setZero();
        if constexpr (ActsApart<Model>) {
          // A pull along the line of centres has no moment about either centre.
          // Pairs out of reach (all of them without a neck) cost one square root.
          const double dist = std::sqrt(dist2);
          const ContactGeometry g{d / dist, 0.0, ri * rj / touch};
          if (dist - touch < model.apart_reach(g, params)) {
            const Vec3 vi = body.point_velocity(i, body.element_arm(i));
            const Vec3 vj = body.point_velocity(j, body.element_arm(j));
            contacts.force_on_first[p] = model.apart(dist - touch, g, PairKinematics{vj - vi}, params);
          }
        }
        contacts.torque_on_first[p].setZero();
        contacts.torque_on_second[p].setZero();
        continue;
      }
      const double dist = std::sqrt(dist2);
      const ContactGeometry g{d * (1.0 / dist), touch - dist, ri * rj / touch};
      // Contact point halfway through the overlap.
      const double arm_i = ri - 0.5 * g.overlap;
      const double arm_j = rj - 0.5 * g.overlap;
      const Vec3 vi = body.point_velocity(i, body.element_arm(i) + arm_i * g.normal);
      const Vec3 vj = body.point_velocity(j, body.element_arm(j) - arm_j * g.normal);
      const Vec3 wi = body.clump_angular_velocity[body.element_owner[i]];
      const Vec3 wj = body.clump_angular_velocity[body.element_owner[j]];
      ContactHistory h = history.load<kRolling>(p);
      const ContactForce f = model(g, PairKinematics{vj - vi, wj - wi}, params, dt, h);
      history.store<kRolling>(p, h);
      const Vec3 n_cross_f = g.normal.cross(f.force_on_i);
      contacts.force_on_first[p] = f.force_on_i;
      contacts.torque_on_first[p] = arm_i * n_cross_f + f.couple_on_i;
      // j feels -F at arm -arm_j*n: (-arm_j n) x (-F) = arm_j n x F.
      contacts.torque_on_second[p] = arm_j * n_cross_f - f.couple_on_i;
    }
  }
}

template <class Model>
void pair_force_pass(const Executor& exec, const BodyView& body, const typename Model::Params& params, double dt,
                     ContactStore& contacts) {
  if (Model::keeps_rolling_torque && !contacts.keeps_rolling_torque)
    throw std::logic_error("pair pass: the model keeps a rolling torque and the contact list has no column for it");
  exec.for_range(contacts.size(), 4096, [&](std::size_t begin, std::size_t end) {
    pair_force_range<Model>(begin, end, body, params, dt, contacts);
  });
}

}  // namespace regolith
