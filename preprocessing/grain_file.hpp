// GRAINS.h5, the product of `regolith segment` and the input of `regolith
// clump`: the label volume (dataset /labels, shape (nz, ny, nx), x fastest) and
// a per-grain table under /grains, one dataset per quantity, SI units in a
// `units` attribute on each.
#pragma once

#include "preprocessing/segment.hpp"

#include <filesystem>
#include <string>

namespace regolith::prep {

struct GrainFileInfo {
  std::string source;  // the volume it was segmented from
  std::string method;
};

/// Writes atomically (temporary file renamed on success).
void write_grain_file(const std::filesystem::path& path, const SegmentResult& result, const GrainFileInfo& info);

struct GrainFile {
  LabelVolume labels;
  std::vector<GrainMeasure> grains;
  std::vector<bool> in_stats;
};

/// Reads a GRAINS.h5 back; InputError naming the file and the dataset on a problem.
GrainFile read_grain_file(const std::filesystem::path& path);

}  // namespace regolith::prep
