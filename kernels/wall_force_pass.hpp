// The wall pass: for one wall, data-parallel over elements, each element's wall
// force, torque and tangential history in its own slot. Walls are static; the
// same contact model as between elements.
#pragma once

#include "engine/parallel.hpp"
#include "kernels/body_view.hpp"
#include "kernels/wall.hpp"

#include <span>

namespace regolith {

/// One wall's slots, one per element. `rolling_torque` is empty unless the
/// model keeps one (Model::keeps_rolling_torque).
struct WallSlots {
  std::span<Vec3> force;
  std::span<Vec3> torque;
  std::span<Vec3> tangential_spring;
  std::span<Vec3> rolling_torque;
};

/// Element e against one wall: its slot k of `out`. Returns whether it touches
/// (false: the slot was zeroed).
template <class Model>
inline bool wall_contact(const Model& model, const BodyView& body, const Wall& wall,
                         const typename Model::Params& params, double dt, std::size_t e, const WallSlots& out,
                         std::size_t k) {
  const ElementId id = static_cast<ElementId>(e);
  const double r = body.element_radius[e];
  ContactGeometry g{};
  if (!wall.touch(body.element_position[e], r, g)) {
    out.tangential_spring[k].setZero();
    if constexpr (Model::keeps_rolling_torque) out.rolling_torque[k].setZero();
    out.force[k].setZero();
    out.torque[k].setZero();
    return false;
  }
  g.effective_radius = r;
  const double arm = r - 0.5 * g.overlap;
  const Vec3 v = body.point_velocity(id, body.element_arm(id) + arm * g.normal);
  ContactHistory h{out.tangential_spring[k], Vec3::Zero()};
  if constexpr (Model::keeps_rolling_torque) h.rolling_torque = out.rolling_torque[k];
  const ContactForce f =
      model(g, PairKinematics{-v, -body.clump_angular_velocity[body.element_owner[e]]}, params, dt, h);
  out.tangential_spring[k] = h.tangential_spring;
  if constexpr (Model::keeps_rolling_torque) out.rolling_torque[k] = h.rolling_torque;
  out.force[k] = f.force_on_i;
  out.torque[k] = arm * g.normal.cross(f.force_on_i) + f.couple_on_i;
  return true;
}

template <class Model>
void wall_force_pass(const Executor& exec, const BodyView& body, const Wall& wall, const typename Model::Params& params,
                     double dt, WallSlots out) {
  const Model model{};
  exec.for_range(body.element_position.size(), 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t e = begin; e < end; ++e) wall_contact(model, body, wall, params, dt, e, out, e);
  });
}

}  // namespace regolith
