#include "preprocessing/segmentation_score.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace regolith::prep {
namespace {

constexpr double kMatchIou = 0.5;
constexpr double kPieceShare = 0.2;  // share of a truth grain that makes a piece of it

std::uint64_t pair_key(std::uint32_t truth, std::uint32_t found) {
  return (static_cast<std::uint64_t>(truth) << 32) | found;
}

struct FoundInfo {
  std::uint64_t voxels = 0;
  std::uint32_t majority = 0;  // label overlapped most, background included
  std::uint64_t majority_voxels = 0;
  int pieces = 0;  // truth grains of which it holds >= kPieceShare
  bool counted_piece = false;
  bool matched_counted = false;
};

struct TruthInfo {
  std::uint64_t voxels = 0;
  int pieces = 0;  // found grains holding >= kPieceShare of it
  bool matched = false;
};

}  // namespace

SegmentationScore score_segmentation(const LabelVolume& truth, const LabelVolume& found,
                                     const std::vector<std::uint32_t>& ignore_truth) {
  if (!(truth.dims == found.dims) || truth.data.size() != found.data.size())
    throw std::invalid_argument("score_segmentation: truth and found label volumes differ in size");

  // Overlap table, accumulated over runs of equal (truth, found) pairs.
  std::unordered_map<std::uint64_t, std::uint64_t> overlap;
  overlap.reserve(4096);
  const std::uint32_t* t = truth.data.data();
  const std::uint32_t* f = found.data.data();
  const std::size_t n = truth.data.size();
  for (std::size_t i = 0; i < n;) {
    const std::uint32_t ti = t[i], fi = f[i];
    std::size_t j = i + 1;
    while (j < n && t[j] == ti && f[j] == fi) ++j;
    if (ti != 0 || fi != 0) overlap[pair_key(ti, fi)] += j - i;
    i = j;
  }

  std::unordered_map<std::uint32_t, TruthInfo> truths;
  std::unordered_map<std::uint32_t, FoundInfo> founds;
  for (const auto& [key, count] : overlap) {
    const auto tl = static_cast<std::uint32_t>(key >> 32), fl = static_cast<std::uint32_t>(key);
    if (tl != 0) truths[tl].voxels += count;
    if (fl != 0) founds[fl].voxels += count;
  }
  const std::unordered_set<std::uint32_t> ignored(ignore_truth.begin(), ignore_truth.end());
  const auto counted = [&](std::uint32_t tl) { return tl != 0 && !ignored.count(tl); };

  // Candidate matches, pieces and majorities.
  std::vector<GrainMatch> candidates;
  for (const auto& [key, count] : overlap) {
    const auto tl = static_cast<std::uint32_t>(key >> 32), fl = static_cast<std::uint32_t>(key);
    if (fl == 0) continue;
    FoundInfo& fo = founds[fl];
    if (count > fo.majority_voxels || (count == fo.majority_voxels && tl < fo.majority))
      fo.majority = tl, fo.majority_voxels = count;
    if (tl == 0) continue;
    TruthInfo& tr = truths[tl];
    if (static_cast<double>(count) >= kPieceShare * static_cast<double>(tr.voxels)) {
      ++tr.pieces;
      ++fo.pieces;
      fo.counted_piece = fo.counted_piece || counted(tl);
    }
    const double iou = static_cast<double>(count) / static_cast<double>(tr.voxels + fo.voxels - count);
    if (iou >= kMatchIou) candidates.push_back({tl, fl, iou});
  }
  std::sort(candidates.begin(), candidates.end(), [](const GrainMatch& a, const GrainMatch& b) {
    if (a.iou != b.iou) return a.iou > b.iou;
    if (a.truth != b.truth) return a.truth < b.truth;
    return a.found < b.found;
  });

  SegmentationScore score;
  std::unordered_set<std::uint32_t> used_found;
  double iou_sum = 0.0;
  for (const GrainMatch& m : candidates) {
    TruthInfo& tr = truths[m.truth];
    if (tr.matched || used_found.count(m.found)) continue;
    tr.matched = true;
    used_found.insert(m.found);
    if (!counted(m.truth)) continue;
    founds[m.found].matched_counted = true;
    score.matches.push_back(m);
    iou_sum += m.iou;
  }
  std::sort(score.matches.begin(), score.matches.end(),
            [](const GrainMatch& a, const GrainMatch& b) { return a.truth < b.truth; });

  for (const auto& [label, tr] : truths) {
    if (!counted(label)) continue;
    ++score.truth_grains;
    if (!tr.matched && tr.pieces >= 2) ++score.over_segmented;
  }
  for (const auto& [label, fo] : founds) {
    if (fo.pieces >= 2 && fo.counted_piece) ++score.under_segmented;
    if (!fo.matched_counted && fo.majority != 0 && ignored.count(fo.majority)) {
      ++score.found_ignored;
      continue;
    }
    ++score.found_grains;
    if (!fo.matched_counted && fo.majority == 0) ++score.found_background;
  }
  score.matched = score.matches.size();
  score.recall = score.truth_grains == 0 ? 1.0 : static_cast<double>(score.matched) / score.truth_grains;
  score.precision = score.found_grains == 0 ? 1.0 : static_cast<double>(score.matched) / score.found_grains;
  score.mean_iou = score.matched == 0 ? 0.0 : iou_sum / static_cast<double>(score.matched);
  return score;
}

}  // namespace regolith::prep
