// Cluster labeling (the paper's Hoshen-Kopelman step) by union-find over a
// raster scan: connected components of a mask, labels 1..N in the order of
// each component's first voxel in x-fastest raster order.
#pragma once

#include "preprocessing/distance_transform.hpp"
#include "preprocessing/volume.hpp"

#include <cstdint>

namespace regolith::prep {

/// Labels the voxels where mask != 0; returns the number of components.
std::uint32_t label_components(const MaskVolume& mask, Neighbourhood nb, LabelVolume& labels);

}  // namespace regolith::prep
