// Per-grain size and shape from a label volume: voxel count, volume, equivalent
// diameter, centroid, the equivalent ellipsoid from the second moments of the
// voxel coordinates (semi-axes a >= b >= c with a = sqrt(5 lambda_1) of the
// covariance of the solid, each voxel counted as a unit cube), the Zingg ratios
// and class, a surface-area estimate and the sphericity it gives, and whether
// the grain touches the edge of the field of view.
#pragma once

#include "preprocessing/volume.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace regolith::prep {

enum class ZinggClass { equidimensional, disc, rod, blade };
const char* zingg_name(ZinggClass c);
/// Zingg (1935) with the boundaries at 2/3: disc b/a > 2/3, c/b <= 2/3; rod b/a <= 2/3, c/b > 2/3.
ZinggClass zingg_class(double b_over_a, double c_over_b);

struct GrainMeasure {
  std::uint32_t label = 0;
  std::uint64_t voxels = 0;
  double volume = 0.0;                                  // m^3
  double equivalent_diameter = 0.0;                     // m, sphere of equal volume
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();   // m, from the volume's corner
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Zero();  // a >= b >= c, m
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();   // columns: directions of a, b, c
  double b_over_a = 1.0, c_over_b = 1.0;
  ZinggClass zingg = ZinggClass::equidimensional;
  double surface_area = 0.0;  // m^2, exposed voxel faces x 2/3 (isotropic-surface correction)
  double sphericity = 0.0;    // Wadell: area of the equal-volume sphere / surface_area
  bool touches_border = false;
  std::array<std::uint32_t, 3> box_lo{}, box_hi{};  // voxel bounding box, inclusive
};

/// One entry per label 1..max present in the volume (labels absent are skipped),
/// in label order. voxel_size must be known (> 0).
std::vector<GrainMeasure> measure_grains(const LabelVolume& labels);

}  // namespace regolith::prep
