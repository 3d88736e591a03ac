// Population statistics of segmented grains, as the paper reports them: the
// grain-size distribution by mass and by number (Figs. 10-11), D10/D50/D90 by
// mass, mean and standard deviation of b/a and c/b (Table 1), and the counts of
// each Zingg class (Fig. 12).
#pragma once

#include "preprocessing/grain_measure.hpp"

#include <array>
#include <vector>

namespace regolith::prep {

struct SizeCurve {
  std::vector<double> diameter;        // m, ascending
  std::vector<double> passing_mass;    // fraction of the mass in grains of at most that diameter
  std::vector<double> passing_number;  // fraction of the grains
};

struct PopulationStats {
  std::size_t grains = 0;
  double d10 = 0, d50 = 0, d90 = 0;  // m, by mass (percent finer)
  double b_over_a_mean = 0, b_over_a_sd = 0, c_over_b_mean = 0, c_over_b_sd = 0;
  std::array<std::size_t, 4> zingg{};  // indexed by ZinggClass
  SizeCurve curve;
};

/// Statistics of the grains where include[k] is true (all when include is empty).
PopulationStats population_stats(const std::vector<GrainMeasure>& grains, const std::vector<bool>& include = {});

/// Diameter at which the mass passing reaches `fraction`, interpolated linearly
/// in log(diameter) between grains.
double diameter_at_passing(const SizeCurve& curve, double fraction);

}  // namespace regolith::prep
