#include "preprocessing/separation.hpp"

#include "preprocessing/connected_components.hpp"
#include "preprocessing/watershed.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace regolith::prep {

SeparationReport separate_watershed(const MaskVolume& mask, const SeparationSettings& s, const Executor& exec,
                                    LabelVolume& labels) {
  const Volume<std::uint32_t> squared = squared_distance_transform(mask, exec);
  SeparationReport r;
  r.h_used = s.h > 0.0 ? s.h : 2.0;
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
