// Marker-controlled flooding, shared by both separation methods: labels grow
// from markers into the mask in order of a relief (highest first, FIFO within a
// level), so each voxel joins the marker it is "deepest" towards. With the
// Euclidean distance map as relief this is the watershed of -EDT; with the
// erosion depth it is the paper's restoration of eroded voxels. Markers for the
// watershed are the regional maxima of the distance map after h-maxima
// suppression (maxima less than h above their saddle merge into their neighbour).
#pragma once

#include "preprocessing/distance_transform.hpp"
#include "preprocessing/volume.hpp"

#include <cstdint>

namespace regolith::prep {

/// Labels 1..N on the regional maxima of the h-maxima transform of the
/// Euclidean distance sqrt(squared_distance) (h in voxels); 0 elsewhere.
/// The squared distances may be 16- or 32-bit; distances are resolved to 1/16 voxel.
template <class Squared>
std::uint32_t hmaxima_markers(const Volume<Squared>& squared_distance, double h, LabelVolume& markers);
extern template std::uint32_t hmaxima_markers(const Volume<std::uint32_t>&, double, LabelVolume&);
extern template std::uint32_t hmaxima_markers(const Volume<std::uint16_t>&, double, LabelVolume&);

/// Grows the labels (markers in, result out) into the voxels where relief > 0
/// (the distance map and the erosion depth are 0 exactly off the mask), in
/// decreasing order of relief, 6-connected. Voxels no marker reaches
/// (a component without a marker) get new labels of their own, one per
/// 6-connected component. Returns the number of labels.
template <class Relief>
std::uint32_t flood_from_markers(const Volume<Relief>& relief, LabelVolume& labels);

extern template std::uint32_t flood_from_markers(const Volume<std::uint32_t>&, LabelVolume&);
extern template std::uint32_t flood_from_markers(const Volume<std::uint16_t>&, LabelVolume&);
extern template std::uint32_t flood_from_markers(const Volume<std::uint8_t>&, LabelVolume&);

}  // namespace regolith::prep
