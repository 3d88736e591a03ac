// An order of points along a space-filling curve (Morton, Z-order), for adding
// clumps to a Simulation so that grains near in space are near in memory. The
// engine keeps clumps, their elements and their contact rows in the order they
// were added; the pair pass and the sums then read the neighbours of a grain
// from nearby cache lines instead of from anywhere in the arrays. A scenario that
// places grains at random (the collapse column) should add them in this order.
#pragma once

#include "engine/types.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace regolith {

/// Indices of `points` sorted by the Morton key of their cell in a grid of
/// spacing `cell` (m) anchored at the points' lower corner; points in the same
/// cell keep their given order. Deterministic. Throws std::invalid_argument for a
/// cell that is not positive or a point that is not finite.
std::vector<std::size_t> spatial_order(std::span<const Vec3> points, double cell);

}  // namespace regolith
