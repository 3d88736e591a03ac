// Fitting a grain with a rigid clump of K spheres, the modelling step of
// Matsushima et al. (2009), "DEM Modeling". Surface points are the centres of
// the grain's exposed voxel faces (every face between a grain voxel and a
// non-grain voxel), so they lie on the surface of the voxelised solid itself
// rather than half a voxel inside it, with their outward normals. Methods, by
// name (a function with the ClumpFitFn signature and a row in clump_methods):
//  - `attraction`, the virtual-attraction scheme of Matsushima and Saomoto
//    (2002): every surface point attracts the sphere whose surface is nearest to
//    it; each sphere's centre and radius move in pseudo-time under the pull of its
//    points (a damped Gauss-Newton step of the residuals d - r, reweighted by
//    1 / max(|d - r|, 0.2) so that it minimises Es's sum of |d - r|, clipped to
//    one voxel per step), points are reassigned after every step, the radius is
//    capped so that a sphere protrudes at most `max_protrusion` beyond the
//    nearest surface point and its centre stays in a grain voxel; spheres that
//    lose all their points are moved to the worst-represented surface point.
//    Initialised by k-means of the grain's voxel centres (farthest-point seeds);
//    stops when no sphere moves more than `tolerance` voxels in a step or Es has
//    not improved for `patience` steps; the best configuration seen is returned.
//  - `inscribed`, for comparison: greedy maximal inscribed spheres of the
//    Euclidean distance transform (the largest sphere first, then the largest
//    whose centre lies outside every sphere chosen so far).
// Lengths are in voxel index units of the source label volume (voxel (x, y, z)
// centred at (x, y, z)).
#pragma once

#include "preprocessing/grain_mass.hpp"
#include "preprocessing/surface_error.hpp"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace regolith::prep {

struct SurfacePoints {
  std::vector<Eigen::Vector3d> points;   // exposed face centres, voxel units
  std::vector<Eigen::Vector3d> normals;  // unit outward normals (axis-aligned)
};

SurfacePoints surface_points(const GrainVoxels& grain);

struct ClumpFitSettings {
  int spheres = 10;             // K
  double max_protrusion = 1.0;  // voxels a sphere may reach beyond the nearest surface point
  double tolerance = 1e-3;      // voxels: converged when no centre or radius changes more in a step
  int patience = 25;            // or when Es has not improved for this many steps
  int max_iterations = 400;     // safety limit (the fit reports converged = false)
  std::size_t min_voxels = 27;  // smaller grains are degenerate
};

struct ClumpFit {
  std::vector<Sphere> spheres;  // voxel units
  double surface_error = 0.0;   // Es of Eq. 1
  int iterations = 0;
  bool converged = true;
};

/// Why a grain cannot be fitted (too few voxels, one voxel thick along an axis,
/// no interior), or nullopt when it can.
std::optional<std::string> degenerate_reason(const GrainVoxels& grain, std::size_t min_voxels);

using ClumpFitFn = ClumpFit (*)(const GrainVoxels&, const SurfacePoints&, const ClumpFitSettings&);

ClumpFit fit_attraction(const GrainVoxels& grain, const SurfacePoints& surface, const ClumpFitSettings& s);
ClumpFit fit_inscribed(const GrainVoxels& grain, const SurfacePoints& surface, const ClumpFitSettings& s);

struct ClumpMethod {
  std::string_view name;
  ClumpFitFn fit;
};

inline constexpr std::array clump_methods{
    ClumpMethod{"attraction", &fit_attraction},
    ClumpMethod{"inscribed", &fit_inscribed},
};

/// nullptr when no method has that name.
inline const ClumpMethod* find_clump_method(std::string_view name) {
  for (const auto& m : clump_methods)
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace regolith::prep
