// Each step of the segmentation pipeline on small volumes with known answers:
// distance transforms against brute force and iterated erosion, labeling,
// thresholds on a bimodal histogram, the watershed splitting two touching balls,
// ellipsoid measures, Zingg classes, size statistics and the vessel wall.
#include "preprocessing/connected_components.hpp"
#include "preprocessing/distance_transform.hpp"
#include "preprocessing/grain_measure.hpp"
#include "preprocessing/histogram.hpp"
#include "preprocessing/population.hpp"
#include "preprocessing/separation.hpp"
#include "preprocessing/vessel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

using namespace regolith;
using namespace regolith::prep;

namespace {

MaskVolume random_mask(Dims d, double fill, unsigned seed) {
  std::mt19937 rng(seed);
  MaskVolume m(d, 1e-6, 0);
  for (auto& v : m.data) v = (rng() % 1000) < fill * 1000;
  return m;
}

MaskVolume balls(Dims d, const std::vector<std::array<double, 4>>& spheres) {  // x, y, z, r in voxels
  MaskVolume m(d, 1e-6, 0);
  for (std::size_t z = 0; z < d.nz; ++z)
    for (std::size_t y = 0; y < d.ny; ++y)
      for (std::size_t x = 0; x < d.nx; ++x)
        for (const auto& s : spheres)
          if (std::pow(x - s[0], 2) + std::pow(y - s[1], 2) + std::pow(z - s[2], 2) <= s[3] * s[3]) m.at(x, y, z) = 1;
  return m;
}

}  // namespace

TEST(DistanceTransform, MatchesBruteForce) {
  const Dims d{13, 11, 9};
  const MaskVolume m = random_mask(d, 0.8, 3);
  const auto edt = squared_distance_transform(m, Executor(2));
  for (std::size_t z = 0; z < d.nz; ++z)
    for (std::size_t y = 0; y < d.ny; ++y)
      for (std::size_t x = 0; x < d.nx; ++x) {
        std::uint64_t best = m.at(x, y, z) ? ~0ull : 0;
        for (std::size_t Z = 0; Z < d.nz && best; ++Z)
          for (std::size_t Y = 0; Y < d.ny; ++Y)
            for (std::size_t X = 0; X < d.nx; ++X)
              if (!m.at(X, Y, Z)) {
                const long dx = long(X) - long(x), dy = long(Y) - long(y), dz = long(Z) - long(z);
                best = std::min<std::uint64_t>(best, dx * dx + dy * dy + dz * dz);
              }
        ASSERT_EQ(edt.at(x, y, z), best) << x << "," << y << "," << z;
      }
}

TEST(DistanceTransform, ErosionDepthEqualsIteratedErosion) {
  const Dims d{14, 12, 10};
  const MaskVolume m = random_mask(d, 0.85, 5);
  for (Neighbourhood nb : {Neighbourhood::six, Neighbourhood::twenty_six}) {
    const auto depth = erosion_depth(m, nb, 9);
    MaskVolume cur = m;
    for (int k = 1; k <= 8; ++k) {
      MaskVolume next = cur;
      for (long z = 0; z < long(d.nz); ++z)
        for (long y = 0; y < long(d.ny); ++y)
          for (long x = 0; x < long(d.nx); ++x) {
            if (!cur.at(x, y, z)) continue;
            for (long dz = -1; dz <= 1; ++dz)
              for (long dy = -1; dy <= 1; ++dy)
                for (long dx = -1; dx <= 1; ++dx) {
                  if (nb == Neighbourhood::six && std::abs(dx) + std::abs(dy) + std::abs(dz) != 1) continue;
                  const long X = x + dx, Y = y + dy, Z = z + dz;
                  if (X < 0 || Y < 0 || Z < 0 || X >= long(d.nx) || Y >= long(d.ny) || Z >= long(d.nz)) continue;
                  if (!cur.at(X, Y, Z)) next.at(x, y, z) = 0;
                }
          }
      cur = next;
      for (std::size_t i = 0; i < m.size(); ++i) ASSERT_EQ(cur.data[i] != 0, depth.data[i] > k) << "erosion " << k;
    }
  }
}

TEST(ConnectedComponents, CountsAndSeparatesByConnectivity) {
  MaskVolume m(Dims{6, 6, 6}, 1e-6, 0);
  m.at(1, 1, 1) = m.at(2, 2, 2) = 1;  // diagonal neighbours: one 26-component, two 6-components
  m.at(4, 4, 4) = m.at(4, 4, 5) = 1;  // face neighbours
  LabelVolume l6, l26;
  EXPECT_EQ(label_components(m, Neighbourhood::six, l6), 3u);
  EXPECT_EQ(label_components(m, Neighbourhood::twenty_six, l26), 2u);
  EXPECT_EQ(l6.at(4, 4, 4), l6.at(4, 4, 5));
  EXPECT_NE(l6.at(1, 1, 1), l6.at(2, 2, 2));
  EXPECT_EQ(l26.at(1, 1, 1), l26.at(2, 2, 2));
  EXPECT_EQ(l6.at(1, 1, 1), 1u);  // first in raster order
}

TEST(ConnectedComponents, USpiralMergesLateLabels) {
  // A U shape whose arms are met first as two provisional labels.
  MaskVolume m(Dims{5, 4, 1}, 1e-6, 0);
  for (int y = 0; y < 4; ++y) m.at(0, y, 0) = m.at(4, y, 0) = 1;
  for (int x = 0; x < 5; ++x) m.at(x, 3, 0) = 1;
  LabelVolume l;
  EXPECT_EQ(label_components(m, Neighbourhood::six, l), 1u);
}

TEST(Histogram, ValleyAndOtsuOnABimodalVolume) {
  GrayVolume g;
  g.dims = {64, 64, 16};
  g.voxel_size = 1e-6;
  g.data.resize(g.dims.count());
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 6.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const bool solid = (i / 64) % 3 == 0;  // a third solid
    g.data[i] = static_cast<std::uint16_t>(std::clamp(std::round((solid ? 120 : 40) + noise(rng)), 0.0, 255.0));
  }
  const Histogram h = gray_histogram(g);
  const ValleyThreshold v = valley_threshold(h);
  EXPECT_NEAR(v.void_peak, 40, 2);
  EXPECT_NEAR(v.solid_peak, 120, 2);
  EXPECT_GT(v.threshold, 65);
  EXPECT_LT(v.threshold, 95);
  const int otsu = otsu_threshold(h);
  EXPECT_GT(otsu, 60);
  EXPECT_LT(otsu, 100);
}

TEST(Histogram, ConstantVolumeIsAClearError) {
  GrayVolume g;
  g.dims = {8, 8, 8};
  g.data.assign(512, 77);
  EXPECT_THROW(valley_threshold(gray_histogram(g)), InputError);
  EXPECT_THROW(otsu_threshold(gray_histogram(g)), InputError);
}

TEST(Separation, WatershedSplitsTwoTouchingBallsAndThresholdingDoesNot) {
  const Dims d{48, 32, 32};
  const MaskVolume m = balls(d, {{15, 16, 16, 10}, {33, 16, 16, 10}});  // overlap: a neck of radius ~4
  LabelVolume plain;
  EXPECT_EQ(label_components(m, Neighbourhood::six, plain), 1u);
  LabelVolume l;
  const auto r = separate_watershed(MaskVolume(m), SeparationSettings{}, Executor(1), l);
  EXPECT_EQ(r.labels, 2u);
  EXPECT_NE(l.at(10, 16, 16), l.at(38, 16, 16));
  // The split sits at the neck.
  EXPECT_EQ(l.at(22, 16, 16), l.at(10, 16, 16));
  EXPECT_EQ(l.at(26, 16, 16), l.at(38, 16, 16));
  LabelVolume e;
  EXPECT_EQ(separate_erosion(MaskVolume(m), SeparationSettings{.erosions = 5}, Executor(1), e).labels, 2u);
  for (std::size_t i = 0; i < m.size(); ++i) ASSERT_EQ(m.data[i] != 0, e.data[i] != 0);  // every voxel restored
}

TEST(GrainMeasure, EllipsoidSemiAxesAndZingg) {
  const double a = 16, b = 10, c = 6;
  LabelVolume l(Dims{40, 30, 20}, 2e-6, 0);
  for (std::size_t z = 0; z < 20; ++z)
    for (std::size_t y = 0; y < 30; ++y)
      for (std::size_t x = 0; x < 40; ++x) {
        const double X = x + 0.5 - 20, Y = y + 0.5 - 15, Z = z + 0.5 - 10;
        if (X * X / (a * a) + Y * Y / (b * b) + Z * Z / (c * c) <= 1.0) l.at(x, y, z) = 3;
      }
  const auto g = measure_grains(l);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].label, 3u);
  EXPECT_NEAR(g[0].semi_axes[0] / 2e-6, a, 0.02 * a);
  EXPECT_NEAR(g[0].semi_axes[1] / 2e-6, b, 0.02 * b);
  EXPECT_NEAR(g[0].semi_axes[2] / 2e-6, c, 0.03 * c);
  EXPECT_NEAR(std::abs(g[0].axes(0, 0)), 1.0, 1e-6);  // a along x
  EXPECT_NEAR(g[0].volume, 4.0 / 3.0 * std::numbers::pi * a * b * c * 8e-18, 0.02 * g[0].volume);
  EXPECT_NEAR(g[0].centroid.x(), 20 * 2e-6, 1e-9);
  EXPECT_EQ(g[0].zingg, zingg_class(b / a, c / b));
  EXPECT_FALSE(g[0].touches_border);
  EXPECT_GT(g[0].sphericity, 0.7);
  EXPECT_LT(g[0].sphericity, 1.0);
}

TEST(GrainMeasure, ZinggBoundaries) {
  EXPECT_EQ(zingg_class(0.9, 0.9), ZinggClass::equidimensional);
  EXPECT_EQ(zingg_class(0.9, 0.5), ZinggClass::disc);
  EXPECT_EQ(zingg_class(0.5, 0.9), ZinggClass::rod);
  EXPECT_EQ(zingg_class(0.5, 0.5), ZinggClass::blade);
}

TEST(Population, PercentilesByMass) {
  // Ten grains of 1 unit volume at d = 1 and one of 90 units: D10 is in the
  // small ones, D50 and D90 at the big one.
  std::vector<GrainMeasure> g;
  for (int k = 0; k < 10; ++k) {
    GrainMeasure m;
    m.volume = 1.0, m.equivalent_diameter = 1.0 + 0.01 * k;
    g.push_back(m);
  }
  GrainMeasure big;
  big.volume = 90.0, big.equivalent_diameter = 4.5;
  g.push_back(big);
  const PopulationStats p = population_stats(g);
  EXPECT_EQ(p.grains, 11u);
  // Passing by mass: 0.01 ... 0.10 over the small grains, then 1.0 at d = 4.5,
  // interpolated linearly in log(d) between the last small grain and the big one.
  auto between = [](double f) { return std::exp(std::log(1.09) + (f - 0.1) / 0.9 * (std::log(4.5) - std::log(1.09))); };
  EXPECT_NEAR(p.d10, 1.09, 1e-12);
  EXPECT_NEAR(p.d50, between(0.5), 1e-12);
  EXPECT_NEAR(p.d90, between(0.9), 1e-12);
  EXPECT_DOUBLE_EQ(p.curve.passing_mass.back(), 1.0);
  EXPECT_NEAR(p.curve.passing_number[9], 10.0 / 11.0, 1e-12);
  const PopulationStats only_small =
      population_stats(g, std::vector<bool>{true, true, true, true, true, true, true, true, true, true, false});
  EXPECT_EQ(only_small.grains, 10u);
  EXPECT_LT(only_small.d90, 1.1);
}

TEST(Vessel, FindsARingWallAndItsAxis) {
  GrayVolume g;
  g.dims = {80, 80, 10};
  g.voxel_size = 1e-6;
  g.data.assign(g.dims.count(), 40);
  std::mt19937 rng(1);
  for (std::size_t z = 0; z < 10; ++z)
    for (std::size_t y = 0; y < 80; ++y)
      for (std::size_t x = 0; x < 80; ++x) {
        const double r = std::hypot(x - 41.0, y - 38.0);
        std::uint16_t v = 40;
        if (r >= 30 && r < 34)
          v = 90;  // the wall
        else if (r < 30 && rng() % 2)
          v = 120;  // grains inside: half solid
        g.at(x, y, z) = v;
      }
  ValleyThreshold levels;
  levels.void_peak = 40, levels.solid_peak = 120, levels.threshold = 80;
  const VesselFit f = find_vessel(g, levels);
  ASSERT_TRUE(f.found);
  EXPECT_NEAR(f.cx, 41.0, 0.6);
  EXPECT_NEAR(f.cy, 38.0, 0.6);
  EXPECT_NEAR(f.inner_radius, 30.0, 1.01);
  const MaskVolume roi = region_inside(g.dims, g.voxel_size, f, 1.0);
  EXPECT_EQ(roi.at(41, 38, 5), 1);
  EXPECT_EQ(roi.at(41, 38 + 31, 5), 0);
  // No ring: a volume cropped inside the vessel.
  GrayVolume inside = g;
  for (auto& v : inside.data) v = v == 90 ? 40 : v;
  for (std::size_t i = 0; i < inside.size(); ++i)
    if (inside.data[i] == 40 && (i % 2)) inside.data[i] = 120;
  EXPECT_FALSE(find_vessel(inside, levels).found);
}

TEST(Vessel, CuppingCorrectionAroundAnOffCentreAxis) {
  // Solid and void checkerboard whose levels drift with the distance from an
  // axis near a corner; after the correction the solid level no longer depends
  // on the radius.
  GrayVolume g;
  g.dims = {48, 40, 6};
  g.voxel_size = 1e-6;
  g.data.resize(g.dims.count());
  VesselFit v;
  v.found = true, v.cx = 3.0, v.cy = 4.0, v.inner_radius = 100, v.outer_radius = 104;
  for (std::size_t z = 0; z < 6; ++z)
    for (std::size_t y = 0; y < 40; ++y)
      for (std::size_t x = 0; x < 48; ++x) {
        const double r = std::hypot(x - v.cx, y - v.cy), drift = 1.0 - 0.3 * r / 60.0;
        const bool solid = (x / 2 + y / 2 + z) % 2 == 0;
        g.at(x, y, z) = static_cast<std::uint16_t>(std::round((solid ? 120.0 : 40.0) * drift));
      }
  const MaskVolume roi(g.dims, g.voxel_size, 1);
  EXPECT_GT(correct_cupping(g, roi, v, 60), 5.0);
  double near = 0, far = 0;
  for (std::size_t z = 0; z < 6; ++z) {
    near = std::max(near, double(g.at(4, 4, z) > 60 ? g.at(4, 4, z) : g.at(5, 4, z)));
    far = std::max(far, double(g.at(46, 38, z) > 60 ? g.at(46, 38, z) : g.at(47, 38, z)));
  }
  EXPECT_NEAR(near, far, 3.0);
}
