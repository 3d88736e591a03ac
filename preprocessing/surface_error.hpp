// How well a clump of spheres represents a grain: the surface error index Es of
// Matsushima et al. (2009), Eq. 1, Es = (1 / (N Req)) sum_j |d_j - r_j|, where
// for each of the N surface points j the representing sphere is the one whose
// surface is nearest to it (smallest |distance to centre - radius|), d_j the
// distance from the point to that sphere's centre, r_j its radius and Req the
// radius of the sphere of the grain's volume; and the ratio of the clump's volume
// (the union of its spheres, overlaps counted once) to the grain's. Lengths here
// are in voxel units of the source label volume (voxel (x, y, z) centred at
// (x, y, z)); Es and the ratio are dimensionless.
#pragma once

#include "preprocessing/grain_mass.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <span>
#include <vector>

namespace regolith::prep {

struct Sphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // voxel index units
  double radius = 0.0;                               // voxels
};

/// Radius of the sphere of `voxels` unit cubes: cbrt(3 voxels / (4 pi)).
double equivalent_radius(std::size_t voxels);

/// Index of the sphere whose surface is nearest to p (the representing element);
/// the first such sphere on a tie. `spheres` must not be empty.
std::size_t representing_sphere(const Eigen::Vector3d& p, std::span<const Sphere> spheres);

/// Es of Eq. 1; `points` and `spheres` must not be empty, req > 0.
double surface_error(std::span<const Eigen::Vector3d> points, std::span<const Sphere> spheres, double req);

/// Volume of the union of the spheres over the grain's voxel count, the union
/// measured by counting voxel centres (sub-sampled `samples`^3 per voxel) of the
/// source grid inside any sphere.
double clump_volume_ratio(const GrainVoxels& grain, std::span<const Sphere> spheres, int samples = 2);

}  // namespace regolith::prep
