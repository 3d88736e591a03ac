// Structure-of-arrays store of elements (the spheres that make up clumps).
// Elements of one clump are contiguous; their ids are stable for the whole run.
#pragma once

#include "engine/memory_use.hpp"
#include "engine/types.hpp"

#include <vector>

namespace regolith {

struct ElementStore {
  std::vector<Vec3> position;     // world frame, m
  std::vector<double> radius;     // m
  std::vector<ClumpId> owner;     // clump the element belongs to
  std::vector<Vec3> body_offset;  // centre in the owner's principal body frame, m
  std::vector<Vec3> force;        // total force on the element, N
  std::vector<Vec3> torque;       // torque about the element centre, N m

  std::size_t size() const { return position.size(); }
  /// Gives back the slack of growing element by element, once set-up is done.
  void shrink_to_fit() { shrink_each(position, radius, owner, body_offset, force, torque); }
};

}  // namespace regolith
