// The segmentation pipeline from a CT gray volume to measured grains, the
// paper's "Image Processing to Detect Individual Particle Shapes": histogram and
// threshold (valley rule, Otsu reported beside it), the vessel wall excluded,
// optional cupping correction, separation of touching grains by a named method,
// phantom grains below a minimum diameter dropped, per-grain measures and the
// population statistics (grains cut by the field of view left out by default).
#pragma once

#include "preprocessing/grain_measure.hpp"
#include "preprocessing/histogram.hpp"
#include "preprocessing/population.hpp"
#include "preprocessing/separation.hpp"
#include "preprocessing/vessel.hpp"

#include <string>
#include <utility>
#include <vector>

namespace regolith::prep {

struct SegmentOptions {
  std::string method = "watershed";  // a name in separation_methods
  SeparationSettings separation;
  std::string threshold_rule = "valley";  // or "otsu"
  double min_diameter = 3.0e-5;           // m; the paper's phantom-grain cut-off
  bool correct_cupping = false;
  /// Watershed: a boundary between two regions brighter than the solid peak
  /// minus this share of the solid-void contrast is a neck inside one grain,
  /// and the regions are merged (0: off).
  double neck_contrast = 0.05;
  bool border_grains_in_stats = false;
  double vessel_margin = 1.0;  // voxels kept clear of the wall's inner face
  int threads = 0;
};

struct ThresholdReport {
  ValleyThreshold valley;
  int otsu = 0;
  int used = 0;
};

struct SegmentResult {
  LabelVolume labels;                // grains 1..N after phantom removal
  std::vector<GrainMeasure> grains;  // labels 1..N in order
  std::vector<bool> in_stats;        // per grain: counted in the population statistics
  Histogram histogram;               // of the region of interest, as thresholded
  ThresholdReport threshold;
  VesselFit vessel;
  double cupping_correction = 0.0;  // largest change, gray levels (0 when off)
  SeparationReport separation;
  std::size_t phantoms_removed = 0;
  std::size_t border_grains = 0;
  PopulationStats population;
  std::vector<std::pair<std::string, double>> timings;  // step name, wall seconds
};

/// Throws InputError for an unusable volume (empty, constant, unknown voxel size).
SegmentResult segment(GrayVolume gray, const SegmentOptions& options);

}  // namespace regolith::prep
