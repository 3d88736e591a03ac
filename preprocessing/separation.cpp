#include "preprocessing/separation.hpp"

#include "preprocessing/connected_components.hpp"
#include "preprocessing/watershed.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace regolith::prep {
namespace {

// Marker dynamic from the size of the grains themselves, so the default needs
// no grain size: the 95th percentile of the distance over the solid is about
// 0.63 of a typical grain's inscribed radius (for a ball, the share of the
// volume deeper than t is (1 - t/R)^3); maxima less than a fifth of that above
// their saddle are corners and ridges of one grain, not two grains.
double automatic_h(const Volume<std::uint32_t>& squared) {
  std::vector<std::uint64_t> counts;
  std::uint64_t total = 0;
  for (std::uint32_t v : squared.data) {
    if (!v) continue;
    if (v >= counts.size()) counts.resize(static_cast<std::size_t>(v) + 1, 0);
    ++counts[v];
    ++total;
  }
  if (!total) return 1.0;
  std::uint64_t seen = 0;
  std::size_t p95 = 0;
  for (; p95 < counts.size(); ++p95) {
    seen += counts[p95];
    if (seen >= total * 95 / 100) break;
  }
  return std::max(0.5, 0.2 * std::sqrt(static_cast<double>(p95)));
}

}  // namespace

SeparationReport separate_watershed(const MaskVolume& mask, const SeparationSettings& s, const Executor& exec,
                                    LabelVolume& labels) {
  const Volume<std::uint32_t> squared = squared_distance_transform(mask, exec);
  SeparationReport r;
  r.h_used = s.h > 0.0 ? s.h : automatic_h(squared);
  r.markers = hmaxima_markers(squared, r.h_used, labels);
  r.labels = flood_from_markers(squared, mask, labels);
  return r;
}

SeparationReport separate_erosion(const MaskVolume& mask, const SeparationSettings& s, const Executor&,
                                  LabelVolume& labels) {
  const int k = std::clamp(s.erosions, 0, 254);
  const Volume<std::uint8_t> depth = erosion_depth(mask, s.erosion_neighbourhood, static_cast<std::uint8_t>(k + 1));
  MaskVolume core(mask.dims, mask.voxel_size, 0);
  for (std::size_t i = 0; i < mask.size(); ++i) core.data[i] = depth.data[i] > k;
  SeparationReport r;
  r.markers = label_components(core, Neighbourhood::six, labels);
  r.labels = flood_from_markers(depth, mask, labels);
  return r;
}

}  // namespace regolith::prep
