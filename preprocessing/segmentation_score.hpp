// Scores a segmentation (a label volume of found grains) against ground-truth
// labels, e.g. a phantom's: a truth grain and a found grain match when their
// intersection over union (IoU) is at least 0.5, which makes a match one-to-one.
// From the matches come recall, precision and the mean IoU; the unmatched grains
// are classified as over-segmented (a truth grain split among found grains) or
// under-segmented (a found grain merging truth grains). One pass over the voxels
// with a sparse table of overlaps, so a 256^3 pair is scored in well under a second.
#pragma once

#include "preprocessing/volume.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace regolith::prep {

struct GrainMatch {
  std::uint32_t truth = 0, found = 0;
  double iou = 0.0;
};

struct SegmentationScore {
  std::size_t truth_grains = 0;      // truth labels present in the volume, less the ignored ones
  std::size_t found_grains = 0;      // found labels present, less those excluded (see score_segmentation)
  std::size_t matched = 0;           // one-to-one matches with IoU >= 0.5 on truth grains not ignored
  double recall = 0.0;               // matched / truth_grains (1 when there is no truth grain)
  double precision = 0.0;            // matched / found_grains (1 when there is no found grain)
  double mean_iou = 0.0;             // over the matches (0 when there is none)
  std::size_t over_segmented = 0;    // unmatched truth grains split among >= 2 found grains holding >= 20% each
  std::size_t under_segmented = 0;   // found grains holding >= 20% of each of >= 2 truth grains
  std::vector<GrainMatch> matches;   // sorted by truth label
  std::size_t found_ignored = 0;     // found grains left out of found_grains (mostly on ignored truth grains)
  std::size_t found_background = 0;  // unmatched found grains mostly on truth background (false positives)
};

/// Scores `found` against `truth` (same dims; 0 = background in both).
///
/// Matching: every (truth, found) pair with IoU >= 0.5 is a match. Such a pair
/// holds more than half of both grains except in the tie of two halves at IoU
/// exactly 0.5; ties are resolved one-to-one by taking pairs in descending IoU
/// (then ascending truth and found label).
///
/// Ignored truth grains (e.g. cut by the border of the field of view, or below a
/// size cutoff) count neither in recall nor as over-segmented, and their matches
/// are not reported. A found grain is left out of the precision denominator when
/// it is not matched to a counted truth grain and the label it overlaps most
/// (background included; ties to the lower label) is an ignored truth grain: it
/// is the segmentation of a grain that is not judged. A found grain lying mostly
/// on background stays in the denominator as a false positive (a vessel wall or
/// a noise blob made into a grain costs precision) and is counted in
/// found_background. Under-segmentation needs at least one of the merged truth
/// grains to be counted (not ignored). Throws std::invalid_argument if the dims differ.
SegmentationScore score_segmentation(const LabelVolume& truth, const LabelVolume& found,
                                     const std::vector<std::uint32_t>& ignore_truth = {});

}  // namespace regolith::prep
