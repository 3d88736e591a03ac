// The heap measurements on heaps of known shape: spheres stacked along a line
// of given slope on a fixed base layer must give that slope by both the paper's
// rule and the line fit; a flat layer gives zero; the void ratio of a column
// follows from its mean surface.
#include "engine/heap_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace regolith::test {
namespace {

struct Heap {
  std::vector<Vec3> position;
  std::vector<double> radius;
  std::vector<std::uint8_t> fixed;
  void add(double x, double z, double r, bool is_fixed) {
    position.emplace_back(x, 0.0, z);
    radius.push_back(r);
    fixed.push_back(is_fixed ? 1 : 0);
  }
};

// A wedge: a fixed row of spheres on the floor, then columns of free spheres
// whose top follows z = base + (x_toe - x) tan(angle) up to a plateau at the wall.
Heap wedge(double angle_deg, double d, double length) {
  Heap h;
  const double r = 0.5 * d;
  const double t = std::tan(angle_deg * std::numbers::pi / 180.0);
  for (double x = r; x < length; x += d) h.add(x, r, r, true);
  const double x_toe = 0.8 * length;
  const double top = d + std::min(0.5 * length, x_toe) * t;  // plateau height
  for (double x = r; x < x_toe; x += 0.25 * d) {
    const double surface = std::min(top, d + (x_toe - x) * t);
    for (double z = d + r; z + r <= surface + 1e-12; z += d) h.add(x, z, r, false);
  }
  return h;
}

TEST(HeapProfile, WedgeOfKnownSlope) {
  const double d = 1.0e-4;
  for (double angle : {15.0, 25.0, 35.0, 45.0}) {
    const Heap h = wedge(angle, d, 60 * d);
    const HeapProfile p = surface_profile(h.position, h.radius, h.fixed, d);
    const SlopeMeasure m = measure_slope(p, d);
    // Columns are whole spheres, so the surface is a staircase of one diameter.
    EXPECT_NEAR(m.angle_fit_deg, angle, 2.0) << angle;
    EXPECT_NEAR(m.angle_rule_deg, angle, 3.0) << angle;
    EXPECT_GE(m.fit_points, 10u);
  }
}

TEST(HeapProfile, FlatLayerHasNoSlope) {
  const double d = 1.0e-4;
  Heap h;
  for (double x = 0.5 * d; x < 40 * d; x += d) {
    h.add(x, 0.5 * d, 0.5 * d, true);
    h.add(x, 1.5 * d, 0.5 * d, false);
  }
  const SlopeMeasure m = measure_slope(surface_profile(h.position, h.radius, h.fixed, d), d);
  EXPECT_NEAR(m.angle_fit_deg, 0.0, 0.5);
  EXPECT_NEAR(m.angle_rule_deg, 0.0, 0.5);
}

TEST(HeapProfile, MeanSurfaceOfAColumn) {
  const double d = 1.0e-4;
  Heap h;
  for (double x = 0.5 * d; x < 10 * d; x += d)
    for (int layer = 0; layer < 7; ++layer) h.add(x, (layer + 0.5) * d, 0.5 * d, false);
  const HeapProfile p = surface_profile(h.position, h.radius, h.fixed, d);
  EXPECT_NEAR(mean_surface_height(p, 10 * d), 7 * d, 1e-12);
  EXPECT_EQ(p.surface.size(), 10u);
}

}  // namespace
}  // namespace regolith::test
