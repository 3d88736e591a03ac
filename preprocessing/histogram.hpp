// Gray-level histogram of a CT volume and the two binarisation thresholds the
// pipeline reports: the paper's rule (the gray level at the valley between the
// void and solid peaks, found on a smoothed histogram) and Otsu's between-class
// variance rule. A voxel is solid when its level is above the threshold.
#pragma once

#include "preprocessing/volume.hpp"

#include <cstdint>
#include <vector>

namespace regolith::prep {

struct Histogram {
  std::vector<std::uint64_t> counts;  // one bin per gray level
  std::uint64_t total = 0;
  int min_level = 0, max_level = 0;  // lowest and highest occupied levels
};

/// Histogram of the voxels where roi != 0 (all voxels when roi is null).
Histogram gray_histogram(const GrayVolume& gray, const MaskVolume* roi = nullptr);

struct ValleyThreshold {
  int threshold = 0;     // level at the valley (solid: level > threshold)
  int void_peak = 0;     // level of the lower (void) peak
  int solid_peak = 0;    // level of the upper (solid) peak
  double smoothing = 0;  // Gaussian sigma (levels) that left exactly two dominant peaks
};

/// The paper's rule. The histogram is smoothed with a Gaussian of growing width
/// until two dominant peaks remain (each holding a real share of the voxels);
/// the threshold is the minimum between them. Throws InputError if the volume
/// has no two phases (e.g. a constant volume).
ValleyThreshold valley_threshold(const Histogram& h);

/// Otsu's threshold: the level maximising the between-class variance.
int otsu_threshold(const Histogram& h);

}  // namespace regolith::prep
