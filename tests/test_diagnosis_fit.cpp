// The diagnosis statistics on responses of known form: a linear lever is fitted
// to its true value with an interval that holds it and narrows with smaller
// errors; a flat lever (the slope angle saturated in the parameter) gets an
// interval spanning the grid; a candidate that fits the cases only by bending
// to each one scores worse held-out than in-sample; log-scale interpolation
// from a zero first value works.
#include "engine/diagnosis_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace regolith::test {
namespace {

CaseResponse linear_case(double offset, double slope, double truth, double sigma, const std::vector<double>& grid) {
  CaseResponse c;
  Observation o{offset + slope * truth, sigma, {}};
  for (double g : grid) o.simulated.push_back(offset + slope * g);
  c.obs.push_back(o);
  return c;
}

TEST(DiagnosisFit, RecoversALinearLeverWithAnHonestInterval) {
  const std::vector<double> grid{0.0, 0.1, 0.2, 0.4};
  const double truth = 0.17;
  std::vector<CaseResponse> cases{linear_case(20, 50, truth, 1.0, grid), linear_case(25, 30, truth, 1.0, grid),
                                  linear_case(22, 40, truth, 1.0, grid)};
  cases[0].obs[0].measured += 0.8;  // noise
  cases[1].obs[0].measured -= 0.5;
  const ParameterFit f = fit_parameter(grid, cases, false, false);
  EXPECT_NEAR(f.value, truth, 0.03);
  EXPECT_LE(f.low, truth);
  EXPECT_GE(f.high, truth);
  EXPECT_LT(f.high - f.low, 0.2);  // not vacuous
  for (auto& c : cases) c.obs[0].sigma = 0.1;
  const ParameterFit tight = fit_parameter(grid, cases, false, false);
  EXPECT_LT(tight.high - tight.low, f.high - f.low);
}

TEST(DiagnosisFit, AFlatLeverGetsTheWholeGrid) {
  const std::vector<double> grid{0.0, 0.1, 0.2, 0.4};
  std::vector<CaseResponse> cases{linear_case(30, 0.5, 0.2, 1.0, grid), linear_case(31, 0.5, 0.2, 1.0, grid)};
  const ParameterFit f = fit_parameter(grid, cases, false, false);
  EXPECT_DOUBLE_EQ(f.low, 0.0);
  EXPECT_DOUBLE_EQ(f.high, 0.4);
}

TEST(DiagnosisFit, HeldOutIsWorseThanInSampleForAnInconsistentCandidate) {
  // Case A wants the parameter high, case B low: one value cannot serve both.
  const std::vector<double> grid{0.0, 1.0};
  std::vector<CaseResponse> cases{linear_case(10, 10, 1.0, 1.0, grid), linear_case(10, 10, 0.0, 1.0, grid)};
  const ParameterFit f = fit_parameter(grid, cases, false, false);
  EXPECT_GT(f.rmse_held_out, f.rmse_in_sample);
  EXPECT_NEAR(f.rmse_held_out, 10.0, 1e-9);  // each held-out case is predicted by the other's value
}

TEST(DiagnosisFit, LogScaleFromZeroAndDiscreteGrids) {
  const std::vector<double> grid{0.0, 1e-5, 1e-4, 1e-3};
  CaseResponse c;
  Observation o{0, 0.5, {}};
  for (double g : grid) o.simulated.push_back(g > 0 ? 10 + 5 * std::log10(g / 1e-5) : 8);
  o.measured = 10 + 5 * std::log10(3e-5 / 1e-5);
  c.obs.push_back(o);
  const ParameterFit f = fit_parameter(grid, {c}, true, false);
  EXPECT_NEAR(std::log10(f.value), std::log10(3e-5), 0.02);
  const ParameterFit d = fit_parameter(grid, {c}, true, true);
  EXPECT_TRUE(d.value == 1e-5 || d.value == 1e-4);
}

TEST(DiagnosisFit, ChiSquareQuantile) {
  EXPECT_NEAR(chi2_quantile_95(1), 3.84, 0.1);
  EXPECT_NEAR(chi2_quantile_95(2), 5.99, 0.05);
  EXPECT_NEAR(chi2_quantile_95(10), 18.31, 0.05);
}

}  // namespace
}  // namespace regolith::test
