// The pair pass: data-parallel over candidate pairs, each pair's force and
// torques (about the two clumps' centres of mass) written to its own slot (no
// atomics, no locks), for any contact model.
#pragma once

#include "engine/contact_store.hpp"
#include "engine/parallel.hpp"
#include "kernels/body_view.hpp"

#include <cmath>
#include <cstdint>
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
                                       const typename Model::Params& model_params, double dt, ContactStore& contacts) {
  const Model model{};
  const typename Model::Params params = model_params;
  constexpr bool kRolling = Model::keeps_rolling_torque;
  // Everything the loop reads or writes through local spans: Eigen's packet
  // stores may alias anything to GCC, which otherwise reloads every array's
  // address from `body` and `contacts` after each store.
  const BodyView view = body;
  const HistoryColumns history{contacts.tangential_spring, contacts.rolling_torque};
  const std::span<const ElementId> first(contacts.first), second(contacts.second);
  const std::span<const ImageShift> image_shift(contacts.image_shift);
  const Vec3 period = contacts.period;
  const std::span<Vec3> force_on_first(contacts.force_on_first), torque_on_first(contacts.torque_on_first),
      torque_on_second(contacts.torque_on_second);
  const std::span<std::uint8_t> live(contacts.slots_live);
  for (std::size_t p = begin; p < end; ++p) {
    const ElementId i = first[p];
    const ElementId j = second[p];
    const Vec3 xi = view.element_position[i];
    const Vec3 xj = view.element_position[j] + ContactStore::offset_of(image_shift[p], period);
    const Vec3 d = xj - xi;
    const double ri = view.element_radius[i];
    const double rj = view.element_radius[j];
    const double touch = ri + rj;
    const double dist2 = d.squaredNorm();
    if (dist2 >= touch * touch) {
      // Apart: the contact is over and its tangential spring released. Slots
      // already zero are left alone (a model with a neck may pull apart pairs,
      // and writes them all).
      if (!ActsApart<Model> && !live[p]) continue;
      live[p] = ActsApart<Model> ? 1 : 0;
      history.store<kRolling>(p, ContactHistory{});
      force_on_first[p].setZero();
      if constexpr (ActsApart<Model>) {
        // A pull along the line of centres has no moment about either centre.
        // Pairs out of reach (all of them without a neck) cost one square root.
        const double dist = std::sqrt(dist2);
        const ContactGeometry g{d / dist, 0.0, ri * rj / touch};
        if (dist - touch < model.apart_reach(g, params)) {
          const Vec3 vi = view.point_velocity(i, view.element_arm(i));
          const Vec3 vj = view.point_velocity(j, view.element_arm(j));
          force_on_first[p] = model.apart(dist - touch, g, PairKinematics{vj - vi}, params);
        }
      }
      torque_on_first[p].setZero();
      torque_on_second[p].setZero();
      continue;
    }
    live[p] = 1;
    const double dist = std::sqrt(dist2);
    const ContactGeometry g{d * (1.0 / dist), touch - dist, ri * rj / touch};
    // Contact point halfway through the overlap.
    const double arm_i = ri - 0.5 * g.overlap;
    const double arm_j = rj - 0.5 * g.overlap;
    // From each clump's centre of mass to the contact point.
    const Vec3 lever_i = view.element_arm(i) + arm_i * g.normal;
    const Vec3 lever_j = view.element_arm(j) - arm_j * g.normal;
    const Vec3 vi = view.point_velocity(i, lever_i);
    const Vec3 vj = view.point_velocity(j, lever_j);
    const Vec3 wi = view.clump_angular_velocity[view.element_owner[i]];
    const Vec3 wj = view.clump_angular_velocity[view.element_owner[j]];
    ContactHistory h = history.load<kRolling>(p);
    const ContactForce f = model(g, PairKinematics{vj - vi, wj - wi}, params, dt, h);
    history.store<kRolling>(p, h);
    // Torques about the clumps' centres: the sums then add a clump's pairs as
    // they come. j feels -F at lever_j: lever_j x (-F) = F x lever_j.
    force_on_first[p] = f.force_on_i;
    torque_on_first[p] = lever_i.cross(f.force_on_i) + f.couple_on_i;
    torque_on_second[p] = f.force_on_i.cross(lever_j) - f.couple_on_i;
  }
}

template <class Model>
void pair_force_pass(const Executor& exec, const BodyView& body, const typename Model::Params& params, double dt,
                     ContactStore& contacts) {
  if (Model::keeps_rolling_torque && !contacts.keeps_rolling_torque)
    throw std::logic_error("pair pass: the model keeps a rolling torque and the contact list has no column for it");
  if (contacts.slots_live.size() != contacts.size()) contacts.slots_live.assign(contacts.size(), 1);
  exec.for_range(contacts.size(), 4096, [&](std::size_t begin, std::size_t end) {
    pair_force_range<Model>(begin, end, body, params, dt, contacts);
  });
}

}  // namespace regolith
