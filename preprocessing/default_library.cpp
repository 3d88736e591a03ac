#include "preprocessing/default_library.hpp"

#include "preprocessing/grain_measure.hpp"
#include "preprocessing/phantom.hpp"

#include <string>

namespace regolith::prep {

GrainLibrary make_default_grain_library(const Executor& exec, const DefaultLibrarySpec& spec) {
  PhantomSpec ph;
  ph.dims = {spec.size, spec.size, spec.size};
  ph.voxel_size = 6.0e-6;
  ph.vessel = false;
  ph.seed = spec.seed;
  const Phantom phantom = make_phantom(ph);
  const std::vector<GrainMeasure> grains = measure_grains(phantom.truth);
  LibraryBuildSettings s;
  s.fit.spheres = spec.spheres;
  s.density = spec.density;
  GrainLibrary lib = build_grain_library(phantom.truth, grains, s, exec).library;
  lib.source = "built-in default: synthetic phantom " + std::to_string(spec.size) + "^3 voxels of 6e-06 m, seed " +
               std::to_string(spec.seed);
  return lib;
}

std::filesystem::path default_library_path(const std::filesystem::path& cache_dir, const DefaultLibrarySpec& spec) {
  return cache_dir / ("default-grain-library-v1-k" + std::to_string(spec.spheres) + "-n" + std::to_string(spec.size) +
                      "-s" + std::to_string(spec.seed) + "-rho" + std::to_string(long(spec.density)) + ".h5");
}

GrainLibrary default_grain_library(const std::filesystem::path& cache_dir, const Executor& exec,
                                   const DefaultLibrarySpec& spec) {
  const auto path = default_library_path(cache_dir, spec);
  if (std::filesystem::exists(path)) {
    try {
      return read_grain_library(path);
    } catch (const InputError&) {
      // An unreadable cache is rebuilt below.
    }
  }
  GrainLibrary lib = make_default_grain_library(exec, spec);
  write_grain_library(path, lib);
  return lib;
}

}  // namespace regolith::prep
