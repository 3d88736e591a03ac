// Structure-of-arrays store of clumps (rigid bodies). A single sphere is a
// one-element clump and goes through the same code path, except that a sphere
// centred on its clump's centre keeps the orientation it was given
// (centred_sphere in engine/integrator.hpp): no force or motion depends on it.
#pragma once

#include "engine/memory_use.hpp"
#include "engine/types.hpp"

#include <cstdint>
#include <vector>

namespace regolith {

struct ClumpStore {
  std::vector<Vec3> position;          // centre of mass, world frame, m
  std::vector<Quat> orientation;       // body (principal) frame to world; as set, for a centred sphere
  std::vector<Vec3> velocity;          // m/s
  std::vector<Vec3> angular_velocity;  // world frame, rad/s
  std::vector<double> mass;            // kg
  std::vector<Vec3> inertia;           // principal moments, kg m^2
  /// Their reciprocals, 1/(kg m^2): the rotation of a body with unequal moments
  /// multiplies by them instead of dividing by the moments several times a step
  /// (the divider bounded kick_drift_place; docs/benchmark-history.md, fourteenth round).
  std::vector<Vec3> inverse_inertia;
  std::vector<Vec3> force;          // N, excluding gravity
  std::vector<Vec3> torque;         // about the centre of mass, N m
  std::vector<std::uint8_t> fixed;  // 1: never moves
  std::vector<TemplateId> shape;
  std::vector<ElementId> first_element;
  std::vector<std::uint32_t> element_count;
  /// Periodic images crossed so far: unwrapped position = position + image * box length.
  std::vector<Image> image;

  std::size_t size() const { return position.size(); }
  /// Gives back the slack of growing clump by clump, once set-up is done.
  void shrink_to_fit() {
    shrink_each(position, orientation, velocity, angular_velocity, mass, inertia, inverse_inertia, force, torque, fixed,
                shape, first_element, element_count, image);
  }
};

}  // namespace regolith
