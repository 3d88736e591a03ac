// Structure-of-arrays store of elements (the spheres that make up clumps).
// Elements of one clump are contiguous; their ids are stable for the whole run.
#pragma once

#include "engine/memory_use.hpp"
#include "engine/types.hpp"

#include <vector>

namespace regolith {

/// What the batched pair pass (kernels/pair_force_batch.hpp) reads of an
/// element, in two cache lines instead of six arrays: its centre and radius,
/// its clump's velocity and angular velocity, and its arm from the clump's
/// centre (centre minus the clump's). Written where elements are placed, so
/// current from a step's placement to its pair pass; after a half kick, until
/// the next placement, its velocities are the ones before the kick.
struct alignas(64) ElementRecord {
  double x, y, z, radius;
  double vx, vy, vz;
  double wx, wy, wz;
  double ax, ay, az;
};

struct ElementStore {
  std::vector<Vec3> position;         // world frame, m
  std::vector<double> radius;         // m
  std::vector<ClumpId> owner;         // clump the element belongs to
  std::vector<Vec3> body_offset;      // centre in the owner's principal body frame, m
  std::vector<Vec3> force;            // total force on the element, N
  std::vector<Vec3> torque;           // torque about the element centre, N m
  std::vector<ElementRecord> record;  // one per element, or none (Simulation::initialize decides)

  std::size_t size() const { return position.size(); }
  /// Gives back the slack of growing element by element, once set-up is done.
  void shrink_to_fit() { shrink_each(position, radius, owner, body_offset, force, torque, record); }
};

}  // namespace regolith
