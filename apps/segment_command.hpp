// Options of `regolith segment` and its entry point.
#pragma once

#include "preprocessing/segment.hpp"

#include <filesystem>
#include <string>

namespace regolith {

struct SegmentCommandOptions {
  std::string volume;  // file, or file.h5:/dataset
  double voxel_size = 0.0;
  prep::SegmentOptions options;
  std::filesystem::path out, labels, json, plots;
  bool quiet = false;
};

int segment_command(const SegmentCommandOptions& options);

}  // namespace regolith
