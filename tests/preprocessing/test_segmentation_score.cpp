// Segmentation scoring on small hand-made label volumes: perfect and permuted
// labels, exact IoU, split and merged grains, one-to-one ties, ignored truth
// grains and false positives on the background.
#include "preprocessing/segmentation_score.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace regolith::prep {
namespace {

LabelVolume volume(std::size_t nx, std::size_t ny = 1, std::size_t nz = 1) { return LabelVolume({nx, ny, nz}, 1e-6); }

// Fills x in [x0, x1) of every row with a label.
void fill(LabelVolume& v, std::size_t x0, std::size_t x1, std::uint32_t label) {
  for (std::size_t z = 0; z < v.dims.nz; ++z)
    for (std::size_t y = 0; y < v.dims.ny; ++y)
      for (std::size_t x = x0; x < x1; ++x) v.at(x, y, z) = label;
}

LabelVolume three_grains() {
  LabelVolume t = volume(40, 4, 4);
  fill(t, 2, 10, 1);
  fill(t, 12, 20, 2);
  fill(t, 22, 36, 3);
  return t;
}

TEST(SegmentationScore, PerfectSegmentation) {
  const LabelVolume t = three_grains();
  const SegmentationScore s = score_segmentation(t, t);
  EXPECT_EQ(s.truth_grains, 3u);
  EXPECT_EQ(s.found_grains, 3u);
  EXPECT_EQ(s.matched, 3u);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.precision, 1.0);
  EXPECT_DOUBLE_EQ(s.mean_iou, 1.0);
  EXPECT_EQ(s.over_segmented, 0u);
  EXPECT_EQ(s.under_segmented, 0u);
  ASSERT_EQ(s.matches.size(), 3u);
  for (std::uint32_t k = 0; k < 3; ++k) EXPECT_EQ(s.matches[k].truth, k + 1);
}

TEST(SegmentationScore, PermutedLabelsStillMatch) {
  const LabelVolume t = three_grains();
  LabelVolume f = t;
  const std::uint32_t permutation[] = {0, 70, 5, 123456};
  for (std::uint32_t& l : f.data) l = permutation[l];
  const SegmentationScore s = score_segmentation(t, f);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.precision, 1.0);
  ASSERT_EQ(s.matches.size(), 3u);
  EXPECT_EQ(s.matches[0].found, 70u);
  EXPECT_EQ(s.matches[1].found, 5u);
  EXPECT_EQ(s.matches[2].found, 123456u);
}

TEST(SegmentationScore, ExactIouOfShiftedBoxes) {
  LabelVolume t = volume(10, 4, 4), f = volume(10, 4, 4);
  fill(t, 2, 6, 1);  // 4x4x4 = 64 voxels
  fill(f, 3, 7, 9);  // shifted by one: 48 shared, union 80
  const SegmentationScore s = score_segmentation(t, f);
  ASSERT_EQ(s.matches.size(), 1u);
  EXPECT_EQ(s.matches[0].found, 9u);
  EXPECT_DOUBLE_EQ(s.matches[0].iou, 48.0 / 80.0);
  EXPECT_DOUBLE_EQ(s.mean_iou, 0.6);
  fill(f, 0, 10, 0);
  fill(f, 4, 8, 9);  // shifted by two: 32 / 96 < 0.5, no match
  EXPECT_EQ(score_segmentation(t, f).matched, 0u);
}

TEST(SegmentationScore, SplitGrainIsOverSegmented) {
  LabelVolume t = volume(20, 2, 2), f = volume(20, 2, 2);
  fill(t, 0, 20, 1);
  fill(f, 0, 8, 1);    // 40%
  fill(f, 8, 16, 2);   // 40%
  fill(f, 16, 20, 3);  // 20%
  const SegmentationScore s = score_segmentation(t, f);
  EXPECT_EQ(s.matched, 0u);
  EXPECT_EQ(s.over_segmented, 1u);
  EXPECT_EQ(s.under_segmented, 0u);
  EXPECT_DOUBLE_EQ(s.recall, 0.0);
  EXPECT_EQ(s.found_grains, 3u);
  // A split that keeps a majority piece still matches and is not over-segmented.
  fill(f, 0, 16, 1);
  const SegmentationScore m = score_segmentation(t, f);
  EXPECT_EQ(m.matched, 1u);
  EXPECT_DOUBLE_EQ(m.matches[0].iou, 0.8);
  EXPECT_EQ(m.over_segmented, 0u);
  EXPECT_DOUBLE_EQ(m.precision, 0.5);
}

TEST(SegmentationScore, MergedGrainsAreUnderSegmented) {
  LabelVolume t = volume(30, 2, 2), f = volume(30, 2, 2);
  fill(t, 0, 10, 1);
  fill(t, 10, 20, 2);
  fill(t, 20, 30, 3);
  fill(f, 0, 30, 4);  // one grain over three: IoU 1/3 each
  SegmentationScore s = score_segmentation(t, f);
  EXPECT_EQ(s.matched, 0u);
  EXPECT_EQ(s.under_segmented, 1u);
  EXPECT_EQ(s.over_segmented, 0u);
  EXPECT_DOUBLE_EQ(s.precision, 0.0);
  // Two of unequal size merged: the larger still matches (IoU 0.6).
  LabelVolume t2 = volume(10, 2, 2), f2 = volume(10, 2, 2);
  fill(t2, 0, 6, 1);
  fill(t2, 6, 10, 2);
  fill(f2, 0, 10, 1);
  s = score_segmentation(t2, f2);
  EXPECT_EQ(s.matched, 1u);
  EXPECT_DOUBLE_EQ(s.matches[0].iou, 0.6);
  EXPECT_EQ(s.under_segmented, 1u);
  EXPECT_DOUBLE_EQ(s.recall, 0.5);
  EXPECT_DOUBLE_EQ(s.precision, 1.0);
}

TEST(SegmentationScore, TieAtHalfIsOneToOne) {
  LabelVolume t = volume(2), f = volume(2);
  fill(t, 0, 2, 1);
  f.at(0, 0, 0) = 1, f.at(1, 0, 0) = 2;  // each half of the truth grain: IoU 0.5
  const SegmentationScore s = score_segmentation(t, f);
  ASSERT_EQ(s.matched, 1u);
  EXPECT_EQ(s.matches[0].found, 1u);  // lower label wins the tie
  EXPECT_DOUBLE_EQ(s.precision, 0.5);
}

TEST(SegmentationScore, IgnoredTruthAndBackground) {
  LabelVolume t = three_grains(), f = three_grains();
  f.at(38, 0, 0) = 8;  // a false positive on the background
  fill(f, 22, 36, 0);
  fill(f, 22, 28, 6);  // grain 3 (ignored) split in two: neither piece judged
  fill(f, 28, 36, 7);
  const SegmentationScore s = score_segmentation(t, f, {3});
  EXPECT_EQ(s.truth_grains, 2u);
  EXPECT_EQ(s.matched, 2u);
  EXPECT_EQ(s.found_ignored, 2u);
  EXPECT_EQ(s.found_background, 1u);
  EXPECT_EQ(s.found_grains, 3u);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.precision, 2.0 / 3.0);
  EXPECT_EQ(s.over_segmented, 0u);  // the split grain is ignored
  for (const GrainMatch& m : s.matches) EXPECT_NE(m.truth, 3u);
}

TEST(SegmentationScore, EmptyVolumesAndMismatchedDims) {
  const LabelVolume t = volume(8), f = volume(8);
  const SegmentationScore s = score_segmentation(t, f);
  EXPECT_EQ(s.truth_grains, 0u);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.precision, 1.0);
  EXPECT_THROW(score_segmentation(t, volume(9)), std::invalid_argument);
}

TEST(SegmentationScore, LargeVolumeInOnePass) {
  LabelVolume t = volume(128, 128, 128), f = volume(128, 128, 128);
  for (std::size_t i = 0; i < t.data.size(); ++i) {
    t.data[i] = static_cast<std::uint32_t>(i / 4096 + 1);          // 512 slabs of 4096 voxels
    f.data[i] = static_cast<std::uint32_t>((i + 512) / 4096 + 1);  // shifted by 1/8 of a slab
  }
  const SegmentationScore s = score_segmentation(t, f);
  EXPECT_EQ(s.truth_grains, 512u);
  EXPECT_EQ(s.matched, 512u);
  EXPECT_NEAR(s.mean_iou, (3584.0 / 4608.0 * 511 + 3584.0 / 4096.0) / 512, 1e-12);
}

}  // namespace
}  // namespace regolith::prep
