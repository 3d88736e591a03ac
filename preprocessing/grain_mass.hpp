// One grain as a voxel set, and its rigid-body mass properties for the DEM
// engine. A GrainVoxels is the grain's own voxels cut out of a label volume into
// a local box with a one-voxel empty margin; positions are in voxel index units
// of the source volume (voxel (x, y, z) has its centre at (x, y, z); metres are
// (index + 0.5) * voxel_size, the convention of volume.hpp). Mass, centre of
// mass and the full inertia tensor come from the voxels themselves, each a
// uniform cube of side voxel_size (its own inertia m h^2 / 6 included), never
// from the overlapping spheres of a clump, which would count overlaps twice.
// SI units throughout the mass properties.
#pragma once

#include "preprocessing/volume.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace regolith::prep {

struct GrainVoxels {
  std::uint32_t label = 0;
  Dims dims;                       // local box, margin included
  std::array<long, 3> origin{};    // source-volume index of local voxel (0, 0, 0)
  double voxel_size = 0.0;         // m
  std::vector<std::uint8_t> mask;  // 1: the grain; x fastest
  std::size_t voxels = 0;          // grain voxels

  /// Whether the source-volume voxel (x, y, z) belongs to the grain (false outside the box).
  bool contains(long x, long y, long z) const {
    const long lx = x - origin[0], ly = y - origin[1], lz = z - origin[2];
    if (lx < 0 || ly < 0 || lz < 0 || lx >= long(dims.nx) || ly >= long(dims.ny) || lz >= long(dims.nz)) return false;
    return mask[dims.index(std::size_t(lx), std::size_t(ly), std::size_t(lz))] != 0;
  }
};

/// The voxels of `label` inside the inclusive voxel box [lo, hi] of `labels`.
GrainVoxels extract_grain(const LabelVolume& labels, std::uint32_t label, const std::array<std::uint32_t, 3>& lo,
                          const std::array<std::uint32_t, 3>& hi);
struct VoxelBox {
  std::array<std::uint32_t, 3> lo{}, hi{};  // inclusive
  std::uint64_t voxels = 0;                 // 0: the label is absent
};
/// The bounding box of every label 0..max of the volume (index = label), in one pass.
std::vector<VoxelBox> label_boxes(const LabelVolume& labels);

/// Every nonzero voxel of `mask` as one grain (tests, synthetic shapes).
GrainVoxels grain_from_mask(const MaskVolume& mask, std::uint32_t label = 1);

struct MassProperties {
  double mass = 0.0;                                             // kg
  double volume = 0.0;                                           // m^3
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();      // m, from the source volume's corner
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();             // kg m^2, about the centre of mass, volume axes
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero();   // kg m^2, ascending
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();  // columns: axes of the moments, right-handed
};

/// Mass properties of the grain's voxels at `density` (kg/m^3).
MassProperties mass_properties(const GrainVoxels& grain, double density);

/// Source-volume positions in metres to the principal body frame (origin at the
/// centre of mass, axes the principal axes): principal_axes^T (p - com).
Eigen::Vector3d to_body_frame(const MassProperties& m, const Eigen::Vector3d& position_m);

/// Voxel index coordinates of the source volume to metres: (p + 0.5) * h.
inline Eigen::Vector3d voxel_to_metres(const Eigen::Vector3d& p, double voxel_size) {
  return (p.array() + 0.5).matrix() * voxel_size;
}

}  // namespace regolith::prep
