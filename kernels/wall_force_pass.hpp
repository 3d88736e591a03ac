// The wall pass: for one wall, data-parallel over elements, each element's wall
// force, torque and tangential history in its own slot. Walls are static; the
// same contact model as between elements.
#pragma once

#include "engine/parallel.hpp"
#include "kernels/body_view.hpp"
#include "kernels/wall.hpp"

#include <span>

namespace regolith {

struct WallSlots {
  std::span<Vec3> force;
  std::span<Vec3> torque;
  std::span<ContactHistory> history;
};

/// Element e against one wall: its force, torque and history slots. Returns
/// whether it touches (false: the slots were zeroed).
template <class Model>
inline bool wall_contact(const Model& model, const BodyView& body, const Wall& wall,
                         const typename Model::Params& params, double dt, std::size_t e, Vec3& force, Vec3& torque,
                         ContactHistory& history) {
  const ElementId id = static_cast<ElementId>(e);
  const double r = body.element_radius[e];
  ContactGeometry g{};
  if (!wall.touch(body.element_position[e], r, g)) {
    history = ContactHistory{};
    force.setZero();
    torque.setZero();
    return false;
  }
  g.effective_radius = r;
  const double arm = r - 0.5 * g.overlap;
  const Vec3 v = body.point_velocity(id, body.element_arm(id) + arm * g.normal);
  const ContactForce f =
      model(g, PairKinematics{-v, -body.clump_angular_velocity[body.element_owner[e]]}, params, dt, history);
  force = f.force_on_i;
  torque = arm * g.normal.cross(f.force_on_i) + f.couple_on_i;
  return true;
}

template <class Model>
void wall_force_pass(const Executor& exec, const BodyView& body, const Wall& wall, const typename Model::Params& params,
                     double dt, WallSlots out) {
  const Model model{};
  exec.for_range(body.element_position.size(), 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t e = begin; e < end; ++e)
      wall_contact(model, body, wall, params, dt, e, out.force[e], out.torque[e], out.history[e]);
  });
}

}  // namespace regolith
