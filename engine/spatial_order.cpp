#include "engine/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>

namespace regolith {
namespace {

/// The low 21 bits of v, spread to every third bit.
std::uint64_t spread_by_three(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffff;
  v = (v | v << 16) & 0x1f0000ff0000ff;
  v = (v | v << 8) & 0x100f00f00f00f00f;
  v = (v | v << 4) & 0x10c30c30c30c30c3;
  v = (v | v << 2) & 0x1249249249249249;
  return v;
}

}  // namespace

std::vector<std::size_t> spatial_order(std::span<const Vec3> points, double cell) {
  if (!(cell > 0.0) || !std::isfinite(cell))
    throw std::invalid_argument("spatial_order: cell must be positive and finite, got " + std::to_string(cell));
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (points.empty()) return order;
  Vec3 lo = points[0];
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!points[k].allFinite())
      throw std::invalid_argument("spatial_order: point " + std::to_string(k) + " is not finite");
    lo = lo.cwiseMin(points[k]);
  }
  // 21 bits per axis: a grid of two million cells along each; farther points
  // share the last cell, which costs locality, not correctness.
  constexpr double kLastCell = 0x1fffff;
  std::vector<std::uint64_t> key(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    std::uint64_t code = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double at = std::min(std::floor((points[k][axis] - lo[axis]) / cell), kLastCell);
      code |= spread_by_three(static_cast<std::uint64_t>(at)) << axis;
    }
    key[k] = code;
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  return order;
}

}  // namespace regolith
