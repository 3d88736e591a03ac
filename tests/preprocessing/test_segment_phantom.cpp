// The whole segmentation pipeline scored against the exact labels of synthetic
// CT phantoms (touching angular and necked grains in a vessel, partial volume,
// blur, noise, optionally cupping and rings), with default settings: the
// issue's targets (recall and precision >= 0.95 at IoU 0.5, mean IoU >= 0.85,
// mean b/a and c/b within 0.02, D50 within 3%), the vessel never in a grain,
// and the same labels for 1 and 2 threads.
#include "preprocessing/grain_measure.hpp"
#include "preprocessing/phantom.hpp"
#include "preprocessing/population.hpp"
#include "preprocessing/segment.hpp"
#include "preprocessing/segmentation_score.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace regolith::prep;

namespace {

PhantomSpec spec_for_tests() {
  PhantomSpec s;
  s.dims = {144, 144, 144};
  s.voxel_size = 6.0e-6;  // grains of ~0.12 mm at 20 voxels across
  s.seed = 7;
  return s;
}

struct Outcome {
  SegmentationScore score;
  PopulationStats truth, found;
};

Outcome run(const Phantom& p, const SegmentOptions& options) {
  const SegmentResult r = segment(p.gray, options);
  // Score on grains a user would measure: not cut by the field of view and
  // above the phantom-grain cut-off.
  LabelVolume truth = p.truth;
  truth.voxel_size = p.gray.voxel_size;
  const std::vector<GrainMeasure> tm = measure_grains(truth);
  std::vector<std::uint32_t> ignore;
  std::vector<bool> truth_in;
  for (const GrainMeasure& g : tm) {
    const bool keep = !g.touches_border && g.equivalent_diameter >= options.min_diameter;
    truth_in.push_back(keep);
    if (!keep) ignore.push_back(g.label);
  }
  Outcome o{score_segmentation(truth, r.labels, ignore), population_stats(tm, truth_in), r.population};
  std::printf("    recall %.3f precision %.3f mean IoU %.3f (truth %zu, found %zu, over %zu, under %zu, on void %zu)\n",
              o.score.recall, o.score.precision, o.score.mean_iou, o.score.truth_grains, o.score.found_grains,
              o.score.over_segmented, o.score.under_segmented, o.score.found_background);
  std::printf("    b/a %.3f vs %.3f, c/b %.3f vs %.3f, D50 %.4g vs %.4g m\n", o.found.b_over_a_mean,
              o.truth.b_over_a_mean, o.found.c_over_b_mean, o.truth.c_over_b_mean, o.found.d50, o.truth.d50);
  return o;
}

void expect_targets(const Outcome& o) {
  EXPECT_GE(o.score.recall, 0.95);
  EXPECT_GE(o.score.precision, 0.95);
  EXPECT_GE(o.score.mean_iou, 0.85);
  EXPECT_NEAR(o.found.b_over_a_mean, o.truth.b_over_a_mean, 0.02);
  EXPECT_NEAR(o.found.c_over_b_mean, o.truth.c_over_b_mean, 0.02);
  EXPECT_NEAR(o.found.d50, o.truth.d50, 0.03 * o.truth.d50);
}

}  // namespace

TEST(SegmentPhantom, WatershedMeetsTheTargetsWithDefaults) {
  const Phantom p = make_phantom(spec_for_tests());
  expect_targets(run(p, SegmentOptions{}));
}

TEST(SegmentPhantom, WatershedMeetsTheTargetsWithCuppingAndRings) {
  PhantomSpec s = spec_for_tests();
  s.cupping = 0.2;
  s.ring_amplitude = 8.0;
  s.seed = 8;
  const Phantom p = make_phantom(s);
  SegmentOptions o;
  o.correct_cupping = true;
  expect_targets(run(p, o));
}

TEST(SegmentPhantom, VesselWallNeverBecomesAGrain) {
  const PhantomSpec s = spec_for_tests();
  const Phantom p = make_phantom(s);
  const SegmentResult r = segment(p.gray, SegmentOptions{});
  ASSERT_TRUE(r.vessel.found);
  const PhantomVessel v = phantom_vessel(s);
  EXPECT_NEAR(r.vessel.cx, v.cx, 1.0);
  EXPECT_NEAR(r.vessel.cy, v.cy, 1.0);
  EXPECT_NEAR(r.vessel.inner_radius, v.inner_radius, 1.5);
  std::size_t in_wall = 0;
  for (std::size_t z = 0; z < s.dims.nz; ++z)
    for (std::size_t y = 0; y < s.dims.ny; ++y)
      for (std::size_t x = 0; x < s.dims.nx; ++x)
        if (std::hypot(x - v.cx, y - v.cy) >= v.inner_radius && r.labels.at(x, y, z)) ++in_wall;
  EXPECT_EQ(in_wall, 0u);
}

TEST(SegmentPhantom, ErosionMethodSeparatesButLessWellThanWatershed) {
  const Phantom p = make_phantom(spec_for_tests());
  const Outcome watershed = run(p, SegmentOptions{});
  for (int k : {2, 4, 7}) {
    SegmentOptions o;
    o.method = "erosion";
    o.separation.erosions = k;
    std::printf("  erosion K = %d\n", k);
    const Outcome e = run(p, o);
    EXPECT_LE(e.score.recall * e.score.precision, watershed.score.recall * watershed.score.precision);
    if (k == 4) {
      EXPECT_GT(e.score.recall, 0.3);  // it does separate grains (plain labeling merges most)
    }
  }
}

TEST(SegmentPhantom, SameLabelsForOneAndTwoThreads) {
  PhantomSpec s = spec_for_tests();
  s.dims = {96, 96, 96};
  const Phantom p = make_phantom(s);
  SegmentOptions one, two;
  one.threads = 1;
  two.threads = 2;
  EXPECT_EQ(segment(p.gray, one).labels.data, segment(p.gray, two).labels.data);
}

TEST(SegmentPhantom, UnusableVolumesAreClearErrors) {
  GrayVolume constant;
  constant.dims = {16, 16, 16};
  constant.voxel_size = 1e-6;
  constant.data.assign(constant.dims.count(), 90);
  EXPECT_THROW(segment(constant, SegmentOptions{}), InputError);
  GrayVolume empty;
  empty.voxel_size = 1e-6;
  EXPECT_THROW(segment(empty, SegmentOptions{}), InputError);
  PhantomSpec small;
  small.dims = {48, 48, 48};
  small.mean_diameter_vox = 10;
  GrayVolume no_voxel = make_phantom(small).gray;
  no_voxel.voxel_size = 0.0;
  EXPECT_THROW(segment(no_voxel, SegmentOptions{}), InputError);
}
