#include "preprocessing/population.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace regolith::prep {

double diameter_at_passing(const SizeCurve& c, double fraction) {
  if (c.diameter.empty()) return 0.0;
  if (fraction <= c.passing_mass.front()) return c.diameter.front();
  for (std::size_t k = 1; k < c.diameter.size(); ++k) {
    if (c.passing_mass[k] < fraction) continue;
    const double f0 = c.passing_mass[k - 1], f1 = c.passing_mass[k];
    const double t = f1 > f0 ? (fraction - f0) / (f1 - f0) : 1.0;
    return std::exp(std::log(c.diameter[k - 1]) + t * (std::log(c.diameter[k]) - std::log(c.diameter[k - 1])));
  }
  return c.diameter.back();
}

PopulationStats population_stats(const std::vector<GrainMeasure>& grains, const std::vector<bool>& include) {
  PopulationStats p;
  std::vector<const GrainMeasure*> chosen;
  for (std::size_t k = 0; k < grains.size(); ++k)
    if (include.empty() || include[k]) chosen.push_back(&grains[k]);
  p.grains = chosen.size();
  if (chosen.empty()) return p;
  std::sort(chosen.begin(), chosen.end(), [](const GrainMeasure* a, const GrainMeasure* b) {
    return a->equivalent_diameter < b->equivalent_diameter;
  });
  double total_volume = 0.0;
  for (const GrainMeasure* g : chosen) total_volume += g->volume;
  double passing = 0.0;
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    passing += chosen[k]->volume;
    p.curve.diameter.push_back(chosen[k]->equivalent_diameter);
    p.curve.passing_mass.push_back(passing / total_volume);
    p.curve.passing_number.push_back(static_cast<double>(k + 1) / static_cast<double>(chosen.size()));
  }
  p.d10 = diameter_at_passing(p.curve, 0.10);
  p.d50 = diameter_at_passing(p.curve, 0.50);
  p.d90 = diameter_at_passing(p.curve, 0.90);
  auto mean_sd = [&](auto value, double& mean, double& sd) {
    double s = 0.0, ss = 0.0;
    for (const GrainMeasure* g : chosen) s += value(*g);
    mean = s / static_cast<double>(chosen.size());
    for (const GrainMeasure* g : chosen) ss += (value(*g) - mean) * (value(*g) - mean);
    sd = chosen.size() > 1 ? std::sqrt(ss / static_cast<double>(chosen.size() - 1)) : 0.0;
  };
  mean_sd([](const GrainMeasure& g) { return g.b_over_a; }, p.b_over_a_mean, p.b_over_a_sd);
  mean_sd([](const GrainMeasure& g) { return g.c_over_b; }, p.c_over_b_mean, p.c_over_b_sd);
  for (const GrainMeasure* g : chosen) ++p.zingg[static_cast<std::size_t>(g->zingg)];
  return p;
}

}  // namespace regolith::prep
