#include "engine/diagnosis_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace regolith {
namespace {

// Position of parameter p on the interpolation axis.
double axis(double p, bool log_scale, double floor) { return log_scale ? std::log(std::max(p, floor)) : p; }

double interpolate(const std::vector<double>& grid, const std::vector<double>& y, double p, bool log_scale) {
  if (grid.size() == 1) return y[0];
  const double floor = log_scale ? (grid[0] > 0.0 ? grid[0] : grid[1] * 1e-3) : 0.0;
  // Between a zero first value and the next, interpolate linearly in p.
  if (log_scale && grid[0] == 0.0 && p <= grid[1]) return y[0] + (y[1] - y[0]) * p / grid[1];
  std::size_t k = 0;
  while (k + 2 < grid.size() && p > grid[k + 1]) ++k;
  const double a = axis(grid[k], log_scale, floor), b = axis(grid[k + 1], log_scale, floor);
  const double t = std::clamp((axis(p, log_scale, floor) - a) / (b - a), 0.0, 1.0);
  return y[k] + t * (y[k + 1] - y[k]);
}

// Candidate parameter values: the grid itself, or a fine sampling along the axis.
std::vector<double> trial_values(const std::vector<double>& grid, bool log_scale, bool discrete) {
  if (discrete) return grid;
  std::vector<double> out;
  for (std::size_t k = 0; k + 1 < grid.size(); ++k)
    for (int s = 0; s < 200; ++s) {
      const double t = s / 200.0;
      if (log_scale && grid[k] > 0.0)
        out.push_back(std::exp(std::log(grid[k]) + t * (std::log(grid[k + 1]) - std::log(grid[k]))));
      else
        out.push_back(grid[k] + t * (grid[k + 1] - grid[k]));
    }
  out.push_back(grid.back());
  return out;
}

struct Best {
  double value, chi2;
  std::vector<double> chi2_curve;
};

Best minimise(const std::vector<double>& grid, const std::vector<CaseResponse>& cases,
              const std::vector<double>& trials, bool log_scale, std::size_t skip) {
  Best b{grid[0], std::numeric_limits<double>::infinity(), {}};
  for (double p : trials) {
    double chi2 = 0.0;
    for (std::size_t c = 0; c < cases.size(); ++c) {
      if (c == skip) continue;
      for (const Observation& o : cases[c].obs) {
        double var = o.sigma * o.sigma;
        if (!o.simulated_variance.empty()) var += interpolate(grid, o.simulated_variance, p, log_scale);
        const double d = o.measured - interpolate(grid, o.simulated, p, log_scale);
        chi2 += d * d / var;
      }
    }
    b.chi2_curve.push_back(chi2);
    if (chi2 < b.chi2) b = {p, chi2, std::move(b.chi2_curve)};
  }
  return b;
}

}  // namespace

double chi2_quantile_95(std::size_t k) {
  // Exact for few degrees of freedom, where Wilson-Hilferty is off by 1 %.
  constexpr double kTable[] = {3.841, 5.991, 7.815, 9.488, 11.070, 12.592, 14.067, 15.507, 16.919, 18.307};
  if (k >= 1 && k <= 10) return kTable[k - 1];
  const double n = static_cast<double>(std::max<std::size_t>(k, 1));
  const double z = 1.6448536269514722;
  const double a = 2.0 / (9.0 * n);
  return n * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

double rmse(const std::vector<double>& r) {
  double s = 0.0;
  for (double x : r) s += x * x;
  return r.empty() ? 0.0 : std::sqrt(s / static_cast<double>(r.size()));
}

ParameterFit fit_parameter(const std::vector<double>& grid, const std::vector<CaseResponse>& cases, bool log_scale,
                           bool discrete) {
  ParameterFit f;
  const std::vector<double> trials = trial_values(grid, log_scale, discrete);
  const std::size_t none = cases.size();
  const Best best = minimise(grid, cases, trials, log_scale, none);
  f.value = best.value;
  f.chi2 = best.chi2;
  // Profile interval: chi2 within 3.84 of its minimum, after scaling the errors so
  // that the best fit has chi2 = degrees of freedom when it fits worse than the
  // stated errors allow (otherwise the interval would claim too much).
  std::size_t observations = 0;
  for (const auto& c : cases) observations += c.obs.size();
  const double dof = std::max(1.0, static_cast<double>(observations) - 1.0);
  const double scale = std::max(1.0, best.chi2 / dof);
  f.low = std::numeric_limits<double>::infinity();
  f.high = -f.low;
  for (std::size_t k = 0; k < trials.size(); ++k)
    if (best.chi2_curve[k] <= best.chi2 + 3.841 * scale) {
      f.low = std::min(f.low, trials[k]);
      f.high = std::max(f.high, trials[k]);
    }
  std::vector<double> in, out;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const Observation& angle = cases[c].obs.front();
    f.predicted.push_back(interpolate(grid, angle.simulated, f.value, log_scale));
    in.push_back(angle.measured - f.predicted.back());
    if (cases.size() > 1) {
      const Best loo = minimise(grid, cases, trials, log_scale, c);
      f.held_out_predicted.push_back(interpolate(grid, angle.simulated, loo.value, log_scale));
    } else {
      f.held_out_predicted.push_back(f.predicted.back());
    }
    out.push_back(angle.measured - f.held_out_predicted.back());
  }
  f.rmse_in_sample = rmse(in);
  f.rmse_held_out = rmse(out);
  return f;
}

}  // namespace regolith
