// Distance transforms of a binary mask, the relief on which grains are split.
// The Euclidean one is exact (Felzenszwalb-Huttenlocher lower envelope of
// parabolas, separable along x, y, z); the chamfer ones give exactly how many
// erosions with the 6- or 26-neighbourhood remove a voxel (city-block and
// chessboard distances). Outside the volume counts as foreground, so grains cut
// by the field of view are not eroded from the cut.
#pragma once

#include "engine/parallel.hpp"
#include "preprocessing/volume.hpp"

#include <cstdint>

namespace regolith::prep {

/// Squared Euclidean distance (voxel units) from each foreground voxel to the
/// nearest background voxel; 0 on background. Saturates at UINT32_MAX when the
/// mask has no background at all.
Volume<std::uint32_t> squared_distance_transform(const MaskVolume& mask, const Executor& exec);

enum class Neighbourhood { six = 6, twenty_six = 26 };

/// Number of erosions (with the given neighbourhood) a foreground voxel
/// survives plus one, capped at cap; 0 on background.
Volume<std::uint8_t> erosion_depth(const MaskVolume& mask, Neighbourhood nb, std::uint8_t cap);

}  // namespace regolith::prep
