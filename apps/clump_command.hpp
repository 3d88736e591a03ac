// Options of `regolith clump` and its entry point: GRAINS.h5 (from `regolith
// segment`) to LIBRARY.h5, one clump of K spheres per grain, with optional
// CLUMPS.csv (one row per sphere: label,x,y,z,r in voxel units of the label
// volume, x fastest, voxel (x, y, z) centred at (x, y, z)), a JSON report and
// the plots of Figs. 16-17 (Es histogram, mean Es against K).
#pragma once

#include "preprocessing/grain_library.hpp"

#include <filesystem>

namespace regolith {

struct ClumpCommandOptions {
  std::filesystem::path grains;  // GRAINS.h5
  std::filesystem::path out;     // LIBRARY.h5
  std::filesystem::path csv, json, plots;
  prep::LibraryBuildSettings settings;  // method, K (settings.fit.spheres), density
  int threads = 0;                      // 0: all cores
  bool quiet = false;
};

int clump_command(const ClumpCommandOptions& options);

}  // namespace regolith
