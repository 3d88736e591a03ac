// The wall pass: data-parallel over elements, each element against the walls
// it has slots for (kernels/wall_slot_list.hpp), its force, torque and history
// in the slot. Walls are static; the same contact model as between elements.
#pragma once

#include "engine/parallel.hpp"
#include "kernels/body_view.hpp"
#include "kernels/wall.hpp"
#include "kernels/wall_slot_list.hpp"

#include <cstdint>
#include <span>

namespace regolith {

/// Element e against one wall, in slot k of `slots`. Returns whether it touches
/// (false: the slot was zeroed).
template <class Model>
inline bool wall_contact(const Model& model, const BodyView& body, const Wall& wall,
                         const typename Model::Params& params, double dt, std::size_t e, const WallSlots& slots,
                         std::size_t k) {
  constexpr bool kRolling = Model::keeps_rolling_torque;
  const HistoryColumns history{slots.tangential_spring, slots.rolling_torque};
  const ElementId id = static_cast<ElementId>(e);
  const double r = body.element_radius[e];
  ContactGeometry g{};
  if (!wall.touch(body.element_position[e], r, g)) {
    history.store<kRolling>(k, ContactHistory{});
    slots.force[k].setZero();
    slots.torque[k].setZero();
    return false;
  }
  g.effective_radius = r;
  const double arm = r - 0.5 * g.overlap;
  const Vec3 v = body.point_velocity(id, body.element_arm(id) + arm * g.normal);
  ContactHistory h = history.load<kRolling>(k);
  const ContactForce f =
      model(g, PairKinematics{-v, -body.clump_angular_velocity[body.element_owner[e]]}, params, dt, h);
  history.store<kRolling>(k, h);
  slots.force[k] = f.force_on_i;
  slots.torque[k] = arm * g.normal.cross(f.force_on_i) + f.couple_on_i;
  return true;
}

/// Every slot of an active wall (active[w] != 0), its liveness kept.
template <class Model>
void wall_force_pass(const Executor& exec, const BodyView& body, std::span<const Wall> walls,
                     std::span<const std::uint8_t> active, const typename Model::Params& params, double dt,
                     const WallSlots& slots) {
  const Model model{};
  exec.for_range(body.element_position.size(), 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t e = begin; e < end; ++e)
      for (std::uint32_t k = slots.start[e]; k < slots.start[e + 1]; ++k)
        if (active[slots.wall[k]])
          slots.live[k] = wall_contact(model, body, walls[slots.wall[k]], params, dt, e, slots, k) ? 1 : 0;
  });
}

}  // namespace regolith
