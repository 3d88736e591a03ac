// The space-filling-curve order that scenarios add clumps in: a permutation,
// stable inside a cell, refusing bad cells and points, and local: lattice
// neighbours of a shuffled lattice end up near in the order (the point of it),
// which a random order does not give.
#include "engine/spatial_order.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace regolith::test {
namespace {

TEST(SpatialOrder, IsAPermutationThatKeepsTheOrderInsideACell) {
  // Points 0, 1 and 4 share the first cell and keep their given order; 2 and 3
  // share a far one.
  const std::vector<Vec3> points{{0.1, 0.1, 0.1}, {0.5, 0.2, 0.9}, {5.5, 5.5, 5.5}, {5.1, 5.9, 5.2}, {0.9, 0.9, 0.0}};
  const std::vector<std::size_t> order = spatial_order(points, 1.0);
  ASSERT_EQ(order.size(), points.size());
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 4, 2, 3}));
}

TEST(SpatialOrder, FollowsTheMortonCurveAcrossCells) {
  // The eight cells of a 2x2x2 block in Z-order: x is the lowest bit, then y, then z.
  std::vector<Vec3> points;
  for (int z = 1; z >= 0; --z)
    for (int y = 1; y >= 0; --y)
      for (int x = 1; x >= 0; --x) points.emplace_back(x + 0.5, y + 0.5, z + 0.5);
  const std::vector<std::size_t> order = spatial_order(points, 1.0);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Vec3& p = points[order[k]];
    const std::size_t code =
        static_cast<std::size_t>(p.x()) + 2 * static_cast<std::size_t>(p.y()) + 4 * static_cast<std::size_t>(p.z());
    EXPECT_EQ(code, k);
  }
}

TEST(SpatialOrder, PutsLatticeNeighboursNearInMemory) {
  // A 32 x 4 x 64 lattice (a collapse column's shape) listed in random order.
  std::vector<Vec3> points;
  for (int z = 0; z < 64; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 32; ++x) points.emplace_back(x, y, z);
  std::mt19937 gen(7);
  std::shuffle(points.begin(), points.end(), gen);
  const auto mean_neighbour_distance = [&](const std::vector<std::size_t>& order) {
    // Rank of each lattice site in the order, then the mean rank gap of +x, +y, +z neighbours.
    std::vector<long> rank(points.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      const Vec3& p = points[order[k]];
      rank[static_cast<std::size_t>(p.x() + 32 * (p.y() + 4 * p.z()))] = static_cast<long>(k);
    }
    double sum = 0.0;
    std::size_t count = 0;
    for (int z = 0; z < 64; ++z)
      for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 32; ++x) {
          const long here = rank[static_cast<std::size_t>(x + 32 * (y + 4 * z))];
          for (const auto& [dx, dy, dz] : {std::array{1, 0, 0}, std::array{0, 1, 0}, std::array{0, 0, 1}}) {
            if (x + dx >= 32 || y + dy >= 4 || z + dz >= 64) continue;
            sum += std::abs(here - rank[static_cast<std::size_t>(x + dx + 32 * (y + dy + 4 * (z + dz)))]);
            ++count;
          }
        }
    return sum / static_cast<double>(count);
  };
  std::vector<std::size_t> given(points.size());
  for (std::size_t k = 0; k < given.size(); ++k) given[k] = k;
  const double random_gap = mean_neighbour_distance(given);
  const double curve_gap = mean_neighbour_distance(spatial_order(points, 1.0));
  // A random order of 8,192 sites puts neighbours about a third of the list
  // apart; the curve puts them within a few hundred, on average.
  EXPECT_GT(random_gap, 2000.0);
  EXPECT_LT(curve_gap, 0.05 * random_gap);
}

TEST(SpatialOrder, RefusesABadCellOrPoint) {
  const std::vector<Vec3> points{{0, 0, 0}, {1, 1, 1}};
  EXPECT_THROW(spatial_order(points, 0.0), std::invalid_argument);
  EXPECT_THROW(spatial_order(points, -1.0), std::invalid_argument);
  EXPECT_THROW(spatial_order(points, std::numeric_limits<double>::infinity()), std::invalid_argument);
  const std::vector<Vec3> bad{{0, 0, 0}, {std::nan(""), 0, 0}};
  EXPECT_THROW(spatial_order(bad, 1.0), std::invalid_argument);
  EXPECT_TRUE(spatial_order(std::vector<Vec3>{}, 1.0).empty());
}

}  // namespace
}  // namespace regolith::test
