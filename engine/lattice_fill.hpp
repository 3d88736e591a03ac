// Placing grains without overlap: clumps on a jittered cubic lattice filling a
// footprint [lo.x, hi.x] x [lo.y, hi.y] from lo.z upwards, in random
// orientations. The lattice spacing is the largest clump's bounding diameter
// plus a gap, so no two clumps can touch whatever their orientation; the
// specimen is then settled under gravity.
#pragma once

#include "engine/simulation.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace regolith {

struct LatticeFill {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();  // hi.z is not a limit: columns grow upwards
  std::uint64_t seed = 1;
  double gap = 0.05;  // free space between bounding spheres, fraction of the spacing
};

/// Initial states for clumps with the given bounding radii, in that order.
/// Throws SetupError if the footprint cannot hold one lattice site.
std::vector<ClumpInit> fill_lattice(const LatticeFill& fill, std::span<const double> bounding_radius);

}  // namespace regolith
