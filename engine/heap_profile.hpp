// Measuring a heap: the free-surface profile (the highest element top in each
// column bin along x), the slope angle by the paper's rule (the height of the
// slope over its width) and by a least-squares line through the profile, and the
// void ratio of a settled column. Pure functions of element positions, so the
// tests can feed them heaps of known slope.
#pragma once

#include "engine/types.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace regolith {

struct HeapProfile {
  double bin = 0.0;             // m, bin width; bin k spans [k bin, (k+1) bin)
  std::vector<double> surface;  // m, highest top of a free element in the bin (base when none)
  std::vector<double> base;     // m, highest top of a fixed element in the bin, else 0 (the floor)
  double x_centre(std::size_t k) const { return (static_cast<double>(k) + 0.5) * bin; }
};

/// Elements with x >= 0; `fixed` marks elements of fixed grains (they make the base).
HeapProfile surface_profile(std::span<const Vec3> position, std::span<const double> radius,
                            std::span<const std::uint8_t> fixed, double bin);

struct SlopeMeasure {
  double angle_rule_deg = 0.0;      // atan((z_top - z_toe) / (x_toe - x_top)), the paper's rule
  double angle_fit_deg = 0.0;       // -atan(slope of the least-squares line through the slope's bins)
  double x_top = 0.0, z_top = 0.0;  // crest: last bin within one grain diameter of the highest surface
  double x_toe = 0.0, z_toe = 0.0;  // toe: first bin past the crest whose surface is within one diameter of its base;
                                    // z_toe is the surface there, so the two ends sit alike on the staircase
  double fit_slope = 0.0, fit_intercept = 0.0;  // z = intercept + slope x over the slope's bins
  std::size_t fit_points = 0;
};

/// `grain_diameter` sets the crest and toe tolerances.
SlopeMeasure measure_slope(const HeapProfile& profile, double grain_diameter);

/// Mean surface height over the bins [0, width).
double mean_surface_height(const HeapProfile& profile, double width);

}  // namespace regolith
