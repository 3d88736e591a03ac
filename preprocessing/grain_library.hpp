// The grain library: one rigid clump template per segmented grain, what DEM
// scenarios draw their grains from, and LIBRARY.h5, the file that holds it.
// build_grain_library fits every grain of a GRAINS.h5 label volume with K
// spheres (in parallel over grains; the result does not depend on the thread
// count), measures Es and the volume ratio, and takes the mass properties from
// the grain's voxels. LIBRARY.h5 layout (SI units, a `units` attribute on every
// dataset; n grains, m spheres in all):
//   /                    attributes format, version, method, spheres_per_grain,
//                        density (kg/m^3), voxel_size (m), source
//   /grains/label        (n) source grain id in GRAINS.h5
//   /grains/first_sphere (n+1) grain k owns spheres first_sphere[k] .. first_sphere[k+1]-1
//   /grains/mass, volume, equivalent_radius (n); centre_of_mass (n,3), m in the source volume
//   /grains/inertia (n,3,3) about the centre of mass, source axes; principal_moments (n,3)
//   ascending; principal_axes (n,3,3) columns = axes, right-handed
//   /grains/surface_error, volume_ratio, b_over_a, c_over_b (n); iterations, converged (n)
//   /spheres/centre_body (m,3) principal body frame; centre_source (m,3); radius (m)
#pragma once

#include "engine/parallel.hpp"
#include "preprocessing/clump_fit.hpp"
#include "preprocessing/grain_mass.hpp"
#include "preprocessing/grain_measure.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace regolith::prep {

struct GrainTemplate {
  std::uint32_t label = 0;                      // grain id in the source label volume
  std::vector<Eigen::Vector3d> centres;         // m, principal body frame (origin at the centre of mass)
  std::vector<Eigen::Vector3d> centres_source;  // m, source volume frame (from its corner)
  std::vector<double> radii;                    // m
  MassProperties mass;                          // from the grain's voxels
  double equivalent_radius = 0.0;               // m
  double surface_error = 0.0;                   // Es, Eq. 1
  double volume_ratio = 0.0;                    // clump (union of spheres) / grain
  double b_over_a = 1.0, c_over_b = 1.0;
  int iterations = 0;
  bool converged = true;
};

struct GrainLibrary {
  std::string method;  // clump method name
  int spheres_per_grain = 0;
  double density = 0.0;     // kg/m^3
  double voxel_size = 0.0;  // m, of the source label volume
  std::string source;       // where the grains came from
  std::vector<GrainTemplate> grains;
};

struct SkippedGrain {
  std::uint32_t label = 0;
  std::string reason;
};

struct LibraryBuildSettings {
  std::string method = "attraction";
  ClumpFitSettings fit;
  double density = 2700.0;             // kg/m^3 (FJS-1, Table 3 of the paper)
  bool include_border_grains = false;  // grains cut by the field of view are skipped unless set
};

struct LibraryBuild {
  GrainLibrary library;               // fitted grains, in label order
  std::vector<SkippedGrain> skipped;  // with the reason
};

/// Fits every grain listed in `grains` (measures of `labels`). Throws
/// std::invalid_argument for an unknown method or a bad setting.
LibraryBuild build_grain_library(const LabelVolume& labels, std::span<const GrainMeasure> grains,
                                 const LibraryBuildSettings& settings, const Executor& exec);

/// Writes atomically; std::runtime_error naming the file on failure or an empty library.
void write_grain_library(const std::filesystem::path& path, const GrainLibrary& library);
/// InputError naming the file and dataset on a problem.
GrainLibrary read_grain_library(const std::filesystem::path& path);

/// CLUMPS.csv: header `label,x,y,z,r`, one row per sphere, in voxel units of
/// the source label volume (voxel (x, y, z) centred at (x, y, z), x fastest).
void write_clumps_csv(const std::filesystem::path& path, const GrainLibrary& library);

}  // namespace regolith::prep
