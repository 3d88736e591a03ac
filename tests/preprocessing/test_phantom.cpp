// The synthetic CT phantom: deterministic, exact disjoint labels inside the
// vessel, touching grains with Table 1 shapes and the requested sizes, gray
// levels and artefacts as specified, necked grains that erosion splits, and
// touching enough that threshold + connected components fails on it.
#include "preprocessing/phantom.hpp"
#include "preprocessing/segmentation_score.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

namespace regolith::prep {
namespace {

PhantomSpec spec(std::size_t n, double diameter, std::uint64_t seed = 1) {
  PhantomSpec s;
  s.dims = {n, n, n};
  s.mean_diameter_vox = diameter;
  s.seed = seed;
  return s;
}

template <class T>
std::uint64_t fnv(const std::vector<T>& v) {
  std::uint64_t h = 1469598103934665603ull;
  for (const T x : v) h = (h ^ static_cast<std::uint64_t>(x)) * 1099511628211ull;
  return h;
}

double radius(const PhantomVessel& v, std::size_t x, std::size_t y) {
  return std::hypot(static_cast<double>(x) + 0.5 - v.cx, static_cast<double>(y) + 0.5 - v.cy);
}

// Connected components (6- or 26-neighbourhood) of the voxels where
// key(i) != 0, neighbours joined when their keys are equal; labels 1..N.
template <class Key>
LabelVolume components(const Dims& d, Key key, bool full = false) {
  LabelVolume out(d, 0.0, 0);
  std::uint32_t next = 0;
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < d.count(); ++seed) {
    const std::uint32_t k = key(seed);
    if (out.data[seed] != 0 || k == 0) continue;
    out.data[seed] = ++next;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      const auto x = static_cast<std::ptrdiff_t>(i % d.nx), y = static_cast<std::ptrdiff_t>((i / d.nx) % d.ny),
                 z = static_cast<std::ptrdiff_t>(i / (d.nx * d.ny));
      for (std::ptrdiff_t dz = -1; dz <= 1; ++dz)
        for (std::ptrdiff_t dy = -1; dy <= 1; ++dy)
          for (std::ptrdiff_t dx = -1; dx <= 1; ++dx) {
            if (!full && std::abs(dx) + std::abs(dy) + std::abs(dz) != 1) continue;
            const std::ptrdiff_t a = x + dx, b = y + dy, c = z + dz;
            if (a < 0 || b < 0 || c < 0 || a >= static_cast<std::ptrdiff_t>(d.nx) ||
                b >= static_cast<std::ptrdiff_t>(d.ny) || c >= static_cast<std::ptrdiff_t>(d.nz))
              continue;
            const std::size_t j =
                d.index(static_cast<std::size_t>(a), static_cast<std::size_t>(b), static_cast<std::size_t>(c));
            if (out.data[j] == 0 && key(j) == k) out.data[j] = next, stack.push_back(j);
          }
    }
  }
  return out;
}

std::vector<std::uint32_t> border_labels(const Phantom& p) {
  std::vector<std::uint32_t> out;
  for (const PhantomGrain& g : p.grains)
    if (g.touches_border) out.push_back(g.label);
  return out;
}

// Whether eroding the grain (6-neighbourhood, K = 1, 2, ...) ever leaves two
// pieces of at least 1% of its voxels each.
bool erosion_splits(const LabelVolume& truth, std::uint32_t label) {
  const Dims& d = truth.dims;
  std::array<std::size_t, 3> lo{d.nx, d.ny, d.nz}, hi{0, 0, 0};
  for (std::size_t z = 0; z < d.nz; ++z)
    for (std::size_t y = 0; y < d.ny; ++y)
      for (std::size_t x = 0; x < d.nx; ++x)
        if (truth.at(x, y, z) == label) {
          lo = {std::min(lo[0], x), std::min(lo[1], y), std::min(lo[2], z)};
          hi = {std::max(hi[0], x), std::max(hi[1], y), std::max(hi[2], z)};
        }
  const Dims box{hi[0] - lo[0] + 3, hi[1] - lo[1] + 3, hi[2] - lo[2] + 3};
  std::vector<int> dist(box.count(), 0);
  std::size_t voxels = 0;
  for (std::size_t z = 1; z + 1 < box.nz; ++z)
    for (std::size_t y = 1; y + 1 < box.ny; ++y)
      for (std::size_t x = 1; x + 1 < box.nx; ++x)
        if (truth.at(x + lo[0] - 1, y + lo[1] - 1, z + lo[2] - 1) == label)
          dist[box.index(x, y, z)] = 1 << 20, ++voxels;
  const std::array<std::size_t, 3> step{1, box.nx, box.nx * box.ny};
  for (std::size_t i = step[2]; i < box.count(); ++i)  // city-block distance, forward then backward
    if (dist[i]) dist[i] = std::min({dist[i], dist[i - 1] + 1, dist[i - step[1]] + 1, dist[i - step[2]] + 1});
  for (std::size_t i = box.count() - step[2]; i-- > 0;)
    if (dist[i]) dist[i] = std::min({dist[i], dist[i + 1] + 1, dist[i + step[1]] + 1, dist[i + step[2]] + 1});
  for (int k = 1;; ++k) {
    const LabelVolume parts = components(box, [&](std::size_t i) { return static_cast<std::uint32_t>(dist[i] > k); });
    std::map<std::uint32_t, std::size_t> sizes;
    for (const std::uint32_t l : parts.data)
      if (l) ++sizes[l];
    if (sizes.empty()) return false;
    int big = 0;
    for (const auto& [l, n] : sizes) big += static_cast<double>(n) >= 0.01 * static_cast<double>(voxels);
    if (big >= 2) return true;
  }
}

TEST(Phantom, SameSeedSamePhantomAnyThreadsOtherSeedDiffers) {
  const Phantom a = make_phantom(spec(64, 10, 7)), b = make_phantom(spec(64, 10, 7)), c = make_phantom(spec(64, 10, 8));
  EXPECT_EQ(fnv(a.gray.data), fnv(b.gray.data));
  EXPECT_EQ(fnv(a.truth.data), fnv(b.truth.data));
  ASSERT_EQ(a.grains.size(), b.grains.size());
  for (std::size_t k = 0; k < a.grains.size(); ++k) EXPECT_EQ(a.grains[k].voxels, b.grains[k].voxels);
  tbb::task_arena one_thread(1);
  const Phantom serial = one_thread.execute([] { return make_phantom(spec(64, 10, 7)); });
  EXPECT_EQ(fnv(a.gray.data), fnv(serial.gray.data));
  EXPECT_EQ(fnv(a.truth.data), fnv(serial.truth.data));
  EXPECT_NE(fnv(a.gray.data), fnv(c.gray.data));
  EXPECT_NE(fnv(a.truth.data), fnv(c.truth.data));
  EXPECT_EQ(a.gray.bits, 8);
  EXPECT_EQ(a.gray.dims, (Dims{64, 64, 64}));
  EXPECT_DOUBLE_EQ(a.truth.voxel_size, 2.0e-6);
}

TEST(Phantom, LabelsAreExactDisjointAndInsideTheVessel) {
  const PhantomSpec s = spec(96, 14);
  const Phantom p = make_phantom(s);
  const PhantomVessel v = phantom_vessel(s);
  ASSERT_GT(p.grains.size(), 100u);
  std::vector<std::size_t> count(p.grains.size() + 1, 0);
  double outermost = 0;
  for (std::size_t z = 0; z < 96; ++z)
    for (std::size_t y = 0; y < 96; ++y)
      for (std::size_t x = 0; x < 96; ++x) {
        const std::uint32_t l = p.truth.at(x, y, z);
        if (l == 0) continue;
        ASSERT_LE(l, p.grains.size());
        ++count[l];
        outermost = std::max(outermost, radius(v, x, y));
      }
  EXPECT_LE(outermost, v.inner_radius - 1.0);  // never in the wall
  for (const PhantomGrain& g : p.grains) {
    EXPECT_EQ(g.label, &g - p.grains.data() + 1);
    EXPECT_EQ(g.voxels, count[g.label]);
    EXPECT_GT(g.voxels, 0u);
  }
  // Each grain inside the field of view is one piece (26-connected: a voxel at a
  // sharp vertex may touch the rest by an edge or a corner only).
  const LabelVolume parts = components(
      p.truth.dims, [&](std::size_t i) { return p.truth.data[i]; }, true);
  std::map<std::uint32_t, std::set<std::uint32_t>> pieces;
  for (std::size_t i = 0; i < parts.data.size(); ++i)
    if (p.truth.data[i]) pieces[p.truth.data[i]].insert(parts.data[i]);
  for (const PhantomGrain& g : p.grains)
    if (!g.touches_border) {
      EXPECT_EQ(pieces[g.label].size(), 1u) << g.label;
    }
}

TEST(Phantom, GrainsTouchEachOther) {
  const Phantom p = make_phantom(spec(96, 14));
  const Dims& d = p.truth.dims;
  std::set<std::pair<std::uint32_t, std::uint32_t>> contacts;
  for (std::size_t z = 0; z < d.nz; ++z)
    for (std::size_t y = 0; y < d.ny; ++y)
      for (std::size_t x = 0; x < d.nx; ++x) {
        const std::uint32_t a = p.truth.at(x, y, z);
        if (a == 0) continue;
        for (const std::uint32_t b :
             {x + 1 < d.nx ? p.truth.at(x + 1, y, z) : 0u, y + 1 < d.ny ? p.truth.at(x, y + 1, z) : 0u,
              z + 1 < d.nz ? p.truth.at(x, y, z + 1) : 0u})
          if (b != 0 && b != a) contacts.insert({std::min(a, b), std::max(a, b)});
      }
  EXPECT_GT(contacts.size(), p.grains.size());  // coordination number above 2
}

TEST(Phantom, GrainShapesFollowTable1AndSizesTheSpec) {
  const Phantom p = make_phantom(spec(128, 14));
  double ba = 0, cb = 0, ba2 = 0, cb2 = 0, dm = 0, dm2 = 0;
  int n = 0, necked = 0;
  for (const PhantomGrain& g : p.grains) {
    if (g.touches_border) continue;
    ++n;
    necked += g.necked;
    ba += g.b_over_a, ba2 += g.b_over_a * g.b_over_a;
    cb += g.c_over_b, cb2 += g.c_over_b * g.c_over_b;
    dm += g.equivalent_diameter_vox, dm2 += g.equivalent_diameter_vox * g.equivalent_diameter_vox;
  }
  ASSERT_GE(n, 200);
  ba /= n, cb /= n, dm /= n;
  EXPECT_NEAR(ba, 0.723, 0.05);
  EXPECT_NEAR(cb, 0.694, 0.05);
  EXPECT_NEAR(std::sqrt(ba2 / n - ba * ba), 0.132, 0.04);
  EXPECT_NEAR(std::sqrt(cb2 / n - cb * cb), 0.143, 0.04);
  EXPECT_NEAR(dm, 14.0, 0.07 * 14.0);
  EXPECT_NEAR(std::sqrt(dm2 / n - dm * dm) / dm, 0.25, 0.08);
  EXPECT_NEAR(static_cast<double>(necked) / n, 0.1, 0.05);
}

TEST(Phantom, HistogramPeaksAtTheVoidAndSolidLevels) {
  const Phantom p = make_phantom(spec(96, 14));
  std::vector<std::size_t> h(256, 0);
  for (const std::uint16_t g : p.gray.data) ++h[g];
  const auto peak = [&](int lo, int hi) {
    return static_cast<int>(std::max_element(h.begin() + lo, h.begin() + hi) - h.begin());
  };
  EXPECT_NEAR(peak(0, 80), 40, 3);
  EXPECT_NEAR(peak(100, 256), 120, 3);
}

TEST(Phantom, PartialVolumeAndVesselLevels) {
  PhantomSpec s = spec(64, 10);
  s.noise_sd = 0, s.blur_sigma_vox = 0;
  const Phantom p = make_phantom(s);
  const PhantomVessel v = phantom_vessel(s);
  const Dims& d = p.truth.dims;
  std::size_t interior = 0, interior_solid = 0, boundary = 0, boundary_partial = 0, wall = 0, wall_ok = 0;
  for (std::size_t z = 1; z + 1 < d.nz; ++z)
    for (std::size_t y = 1; y + 1 < d.ny; ++y)
      for (std::size_t x = 1; x + 1 < d.nx; ++x) {
        const std::uint32_t l = p.truth.at(x, y, z);
        const int g = p.gray.at(x, y, z);
        const double r = radius(v, x, y);
        if (r > v.inner_radius + 1.0 && r < v.outer_radius - 1.0) ++wall, wall_ok += g == 85;
        bool same = true, void_face = false;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const std::uint32_t n = p.truth.at(x + dx, y + dy, z + dz);
              same = same && n == l;
              void_face = void_face || (std::abs(dx) + std::abs(dy) + std::abs(dz) == 1 && n == 0);
            }
        if (same && l != 0 && !p.grains[l - 1].necked) ++interior, interior_solid += g == 120;
        if (void_face && l != 0) ++boundary, boundary_partial += g > 40 && g < 120;
      }
  EXPECT_EQ(interior_solid, interior);
  EXPECT_GT(interior, 1000u);
  EXPECT_GT(boundary_partial, boundary / 2);
  EXPECT_EQ(wall_ok, wall);
  EXPECT_GT(wall, 1000u);
}

TEST(Phantom, CuppingDarkensTheCentreAsSpecified) {
  PhantomSpec s = spec(64, 10);
  s.noise_sd = 0;
  const Phantom plain = make_phantom(s);
  s.cupping = 0.2;
  const Phantom cupped = make_phantom(s);
  ASSERT_EQ(fnv(plain.truth.data), fnv(cupped.truth.data));
  const PhantomVessel v = phantom_vessel(s);
  for (std::size_t z = 0; z < 64; z += 7)
    for (std::size_t y = 0; y < 64; ++y)
      for (std::size_t x = 0; x < 64; ++x) {
        const double q = std::min(radius(v, x, y) / v.inner_radius, 1.0);
        const double expected = plain.gray.at(x, y, z) * (1.0 - 0.2 * (1.0 - q * q));
        ASSERT_NEAR(cupped.gray.at(x, y, z), expected, 1.0) << x << " " << y << " " << z;
      }
}

TEST(Phantom, RingArtefactsAreConcentric) {
  PhantomSpec s = spec(64, 10);
  s.noise_sd = 0;
  const Phantom plain = make_phantom(s);
  s.ring_amplitude = 10;
  const Phantom ringed = make_phantom(s);
  const PhantomVessel v = phantom_vessel(s);
  std::map<int, std::pair<int, int>> range;  // radius bin -> min, max of the difference
  for (std::size_t z = 0; z < 64; ++z)
    for (std::size_t y = 0; y < 64; ++y)
      for (std::size_t x = 0; x < 64; ++x) {
        const int diff = ringed.gray.at(x, y, z) - plain.gray.at(x, y, z);
        auto [it, fresh] = range.try_emplace(static_cast<int>(radius(v, x, y)), diff, diff);
        it->second = {std::min(it->second.first, diff), std::max(it->second.second, diff)};
      }
  int rings = 0, quiet = 0;
  for (const auto& [bin, mm] : range) {
    EXPECT_LE(mm.second - mm.first, 2) << bin;  // one offset per ring, up to rounding
    EXPECT_LE(std::max(-mm.first, mm.second), 11) << bin;
    rings += std::max(-mm.first, mm.second) >= 4;
    quiet += std::max(-mm.first, mm.second) <= 1;
  }
  EXPECT_GE(rings, 3);
  EXPECT_GT(quiet, static_cast<int>(range.size()) / 2);
}

TEST(Phantom, NeckedGrainsAreNonConvex) {
  PhantomSpec s = spec(96, 14);
  s.necked_fraction = 0.4;
  const Phantom p = make_phantom(s);
  int necked = 0, necked_split = 0, convex = 0, convex_split = 0;
  for (const PhantomGrain& g : p.grains) {
    if (g.touches_border) continue;
    if (g.necked) {
      ++necked, necked_split += erosion_splits(p.truth, g.label);
    } else if (convex < 40) {
      ++convex, convex_split += erosion_splits(p.truth, g.label);
    }
  }
  ASSERT_GE(necked, 20);
  EXPECT_GE(necked_split, 0.4 * necked);
  EXPECT_LE(convex_split, convex / 8);
}

TEST(Phantom, ThresholdAndComponentsMergeTheGrains) {
  const PhantomSpec s = spec(96, 14);
  const Phantom p = make_phantom(s);
  const PhantomVessel v = phantom_vessel(s);
  // Solid inside the vessel (the wall left out, or it would join everything).
  const LabelVolume found = components(p.gray.dims, [&](std::size_t i) {
    const std::size_t x = i % 96, y = (i / 96) % 96;
    return static_cast<std::uint32_t>(p.gray.data[i] > 80 && radius(v, x, y) < v.inner_radius - 0.5);
  });
  const SegmentationScore score = score_segmentation(p.truth, found, border_labels(p));
  std::printf("    threshold + 6-connected components: recall %.3f precision %.3f, %zu under-segmented\n", score.recall,
              score.precision, score.under_segmented);
  EXPECT_GT(score.truth_grains, 80u);
  EXPECT_LT(score.recall, 0.6);
  EXPECT_GE(score.under_segmented, 1u);
  // The truth itself scores perfectly.
  const SegmentationScore self = score_segmentation(p.truth, p.truth, border_labels(p));
  EXPECT_DOUBLE_EQ(self.recall, 1.0);
  EXPECT_DOUBLE_EQ(self.precision, 1.0);
  EXPECT_DOUBLE_EQ(self.mean_iou, 1.0);
}

TEST(Phantom, MaxGrainsAndNoVessel) {
  PhantomSpec s = spec(48, 8);
  s.max_grains = 25;
  EXPECT_EQ(make_phantom(s).grains.size(), 25u);
  s.max_grains = 0;
  s.vessel = false;
  const Phantom p = make_phantom(s);
  EXPECT_GT(p.grains.size(), 60u);
  EXPECT_EQ(std::count(p.gray.data.begin(), p.gray.data.end(), std::uint16_t{85}) * 50 < 48 * 48 * 48, true);
}

TEST(Phantom, RejectsImpossibleSpecs) {
  PhantomSpec s = spec(32, 8);
  s.dims.nz = 0;
  EXPECT_THROW(make_phantom(s), std::invalid_argument);
  s = spec(32, 1.0);
  EXPECT_THROW(make_phantom(s), std::invalid_argument);
  s = spec(32, 20);  // vessel narrower than a grain
  EXPECT_THROW(make_phantom(s), std::invalid_argument);
  s = spec(32, 8);
  s.supersample = 0;
  EXPECT_THROW(make_phantom(s), std::invalid_argument);
}

}  // namespace
}  // namespace regolith::prep
