// The statistics of `regolith diagnose`, free of simulation: given measured
// slope angles per case and simulated ones on a grid of one extension parameter,
// fit the parameter by weighted least squares on an interpolated response,
// give its 95 % interval from the chi-square profile (so a weak lever gets a
// wide interval), and score the fit on held-out cases (leave-one-out), so a
// flexible extension cannot win by overfitting.
#pragma once

#include <cstddef>
#include <vector>

namespace regolith {

/// One measured quantity of a case against its simulated response on the grid.
struct Observation {
  double measured = 0.0;
  double sigma = 0.0;             // 1-sigma of the measurement (and of the simulation, if simulated_variance is empty)
  std::vector<double> simulated;  // one per grid value (mean over repeats)
  /// Optional, one per grid value: the variance of the simulated mean there
  /// (its standard error squared), interpolated and added to sigma^2 (runs can
  /// scatter far more at some parameter values than at others).
  std::vector<double> simulated_variance = {};
};

/// A case's observations; the first is the slope angle, which the RMSEs report.
struct CaseResponse {
  std::vector<Observation> obs;
};

struct ParameterFit {
  double value = 0.0;
  double low = 0.0, high = 0.0;   // 95 % interval (clipped to the grid: a bound at the grid's end is open)
  double chi2 = 0.0;              // at the fitted value
  double rmse_in_sample = 0.0;    // of the first observation (the slope angle)
  double rmse_held_out = 0.0;     // leave-one-out; equals in-sample when there is one case
  std::vector<double> predicted;  // per case, first observation at the fitted value
  std::vector<double> held_out_predicted;
};

/// `grid` ascending; `log_scale` interpolates in log(parameter) (the grid's first
/// value may be 0, interpolated linearly to the next); `discrete` fits only grid values.
ParameterFit fit_parameter(const std::vector<double>& grid, const std::vector<CaseResponse>& cases, bool log_scale,
                           bool discrete);

/// The 0.95 quantile of chi-square with k degrees of freedom (a table to 10, then Wilson-Hilferty).
double chi2_quantile_95(std::size_t k);

double rmse(const std::vector<double>& residuals);

}  // namespace regolith
