// The built-in default grain library, so demos and tests need no external CT
// data: a synthetic phantom of angular FJS-1-like grains (make_phantom with
// 6 um voxels and the default 20-voxel grains, no vessel, a fixed seed), its
// exact truth labels fitted with the virtual-attraction method at K spheres and
// FJS-1's grain density. Generation is deterministic (the same library for any
// thread count) and takes a few seconds; default_grain_library caches the result
// as an HDF5 grain library in a directory the caller names and reads it back on
// later calls.
#pragma once

#include "engine/parallel.hpp"
#include "preprocessing/grain_library.hpp"

#include <cstdint>
#include <filesystem>

namespace regolith::prep {

struct DefaultLibrarySpec {
  int spheres = 10;       // K
  std::size_t size = 96;  // phantom voxels along each axis
  std::uint64_t seed = 2009;
  double density = 2700.0;  // kg/m^3
};

/// Builds the library in memory.
GrainLibrary make_default_grain_library(const Executor& exec, const DefaultLibrarySpec& spec = {});

/// The cache file of a spec inside `cache_dir` (its name encodes the spec and a format version).
std::filesystem::path default_library_path(const std::filesystem::path& cache_dir, const DefaultLibrarySpec& spec = {});

/// Reads the cached library from `cache_dir`, or builds it and writes the cache
/// (atomically, so concurrent first uses are safe) when absent or unreadable.
GrainLibrary default_grain_library(const std::filesystem::path& cache_dir, const Executor& exec,
                                   const DefaultLibrarySpec& spec = {});

}  // namespace regolith::prep
