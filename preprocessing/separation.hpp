// Separation of touching grains in a binary mask, by name: `watershed` (the
// default: Euclidean distance map, h-maxima markers, marker-controlled flooding)
// and `erosion` (the paper: erode K times, label the clusters, give the eroded
// voxels back to their clusters in order of depth). Adding a method is a
// function with the SeparationFn signature (it takes the mask over, so it can
// free it once its relief is made) and a row in separation_methods.
#pragma once

#include "engine/parallel.hpp"
#include "preprocessing/distance_transform.hpp"
#include "preprocessing/volume.hpp"

#include <array>
#include <cstdint>
#include <string_view>

namespace regolith::prep {

struct SeparationSettings {
  double h = 0.0;            // watershed: marker dynamic in voxels; 0 picks it from the distance map
  double merge_ratio = 0.3;  // watershed: merge neighbours whose saddle is within this share of the lower peak
  // Watershed: merge neighbours whose shared boundary is as bright as solid
  // (mean gray above neck_level: a neck, not a contact). Off without gray.
  const Volume<std::uint8_t>* gray = nullptr;
  double neck_level = 0.0;
  int erosions = 4;  // erosion: K (the paper found 4 best)
  Neighbourhood erosion_neighbourhood = Neighbourhood::six;
};

struct SeparationReport {
  std::uint32_t labels = 0;  // grains found (before phantom removal)
  double h_used = 0.0;       // watershed only
  std::uint32_t markers = 0;
};

using SeparationFn = SeparationReport (*)(MaskVolume&&, const SeparationSettings&, const Executor&, LabelVolume&);

SeparationReport separate_watershed(MaskVolume&& mask, const SeparationSettings& s, const Executor& exec,
                                    LabelVolume& labels);
SeparationReport separate_erosion(MaskVolume&& mask, const SeparationSettings& s, const Executor& exec,
                                  LabelVolume& labels);

struct SeparationMethod {
  std::string_view name;
  SeparationFn run;
};

inline constexpr std::array separation_methods{
    SeparationMethod{"watershed", &separate_watershed},
    SeparationMethod{"erosion", &separate_erosion},
};

/// nullptr when no method has that name.
inline const SeparationMethod* find_separation_method(std::string_view name) {
  for (const auto& m : separation_methods)
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace regolith::prep
