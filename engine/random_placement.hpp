// Random sequential placement of non-overlapping bounding spheres in a column
// [0, width] x [0, depth) x [0, height), periodic along y, so clumps of any
// shape and orientation start apart. Spheres go in the order given; each tries
// random positions until one is free, and the column grows upwards by a few
// per cent whenever a sphere finds no room. Seeded and serial: the same inputs
// give the same placement on any machine.
#pragma once

#include "engine/types.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace regolith {

struct PlacementBox {
  double width = 0.0;   // m, x from 0
  double depth = 0.0;   // m, periodic y from 0
  double height = 0.0;  // m, starting height of the column (it grows when full)
  double floor = 0.0;   // m, lowest z a sphere may reach
  std::uint64_t seed = 1;
  int attempts = 400;  // random tries per sphere before the column grows
};

/// Centres for spheres of the given radii. Throws SetupError if a sphere is
/// wider than the column.
std::vector<Vec3> place_spheres(const PlacementBox& box, std::span<const double> radius);

}  // namespace regolith
