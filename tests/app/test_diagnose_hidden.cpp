// `regolith diagnose` must find an effect hidden in data. Each test makes
// "measured" data by running regolith with one extension switched on at a value
// drawn from a seeded range (or none, for the control), on other seeds than the
// diagnosis uses, adds noise, keeps only the CSV, and hands it to `diagnose`,
// which must name the hidden cause, give an interval that holds the hidden value
// without spanning the whole grid, a gain above 2 (RMSE before over after) and
// a held-out RMSE better than the baseline's; the control must come
// back "none". Two cases, at Earth's and the Moon's gravity, one experiment per
// case. Cohesion matters more where grains weigh less, and cohesive heaps
// scatter 2-3 deg from seed to seed where cohesionless ones scatter under 1 deg
// (docs/diagnosis.md), so its test is built as a careful experimenter would:
// four cases (Earth's gravity at grain sizes x1, x2 and x4, the Moon's at x2; the
// Bond number w/(rho g d^2) spans a factor 96, so the largest grains are an
// anchor that cohesion leaves nearly alone and rolling resistance does not),
// each measured three times and reported as the mean with its standard error,
// three repeats per grid point so the diagnosis measures the cohesive runs' own
// scatter, and a cohesion model with a neck (contact.cohesion_range), without
// which cohesion barely acts on a flow. 300 spheres. The diagnoses share one run cache, so runs common to
// several tests are made once. Label `diagnosis` (tens of minutes).
#include "cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace regolith::test;

namespace {

const std::string kBase = "--set grains=300 --set elements=1 --set rest.min_time=0.3 --set max_time=1.0";
struct Condition {
  std::string gravity, size_scale;
};
const std::vector<Condition> kTwoGravities = {{"9.81", "1"}, {"1.62", "1"}};
// Not the Moon's gravity with the small grains: without the neck a heap there
// stands as a block at one seed and flows at the next from w of about 1.5e-4
// J/m^2 (with the neck, even the larger grains do from 3e-4), and a slope angle
// says little (docs/diagnosis.md).
const std::vector<Condition> kGravitiesAndSizes = {{"9.81", "1"}, {"9.81", "2"}, {"9.81", "4"}, {"1.62", "2"}};

struct Truth {
  double angle, void_ratio;
};

Truth run_truth(const std::string& sets, const fs::path& dir) {
  const auto r = run("collapse --quiet --no-plot --threads 2 " + kBase + " " + sets + " --out " + dir.string());
  EXPECT_EQ(r.status, 0) << r.output;
  const std::string json = read_text(dir / "RESULT.json");
  auto value = [&](const std::string& key) {
    const auto at = json.find("\"" + key + "\":");
    return std::stod(json.substr(json.find_first_not_of(' ', at + key.size() + 3)));
  };
  return {value("slope_angle_fit_deg"), value("initial_void_ratio")};
}

// Measured data with the hidden setting (e.g. "--set contact.cohesion=1e-4"):
// the mean of `experiments` runs per case on seeds 1001, 1002, ..., with noise of
// 0.5 deg and 0.01 in void ratio. The stated sigmas, at least 1.0 deg and 0.02,
// also cover the seed-to-seed scatter of the model (0.84 deg over 15 seeds for
// cohesionless heaps); with several experiments the angle's sigma is the
// standard error of their mean where that is larger.
fs::path make_measured(const fs::path& dir, const std::string& hidden, std::mt19937_64& rng,
                       const std::vector<Condition>& conditions = kTwoGravities, int experiments = 1) {
  std::normal_distribution<double> angle_noise(0.0, 0.5), void_noise(0.0, 0.01);
  const fs::path csv = dir / "measured.csv";
  std::ofstream out(csv);
  out << "case,gravity,size_scale,slope_angle_deg,sigma_slope_angle_deg,initial_void_ratio,sigma_initial_void_"
         "ratio\n";
  for (const Condition& c : conditions) {
    const std::string name = "g" + c.gravity + "-x" + c.size_scale;
    std::vector<Truth> runs;
    for (int e = 0; e < experiments; ++e) {
      const fs::path truth_dir = dir / ("truth-" + name + "-" + std::to_string(e));
      runs.push_back(run_truth("--set gravity=" + c.gravity + " --set size_scale=" + c.size_scale +
                                   " --set seed=" + std::to_string(1001 + e) + " " + hidden,
                               truth_dir));
      fs::remove_all(truth_dir);  // no trace of the truth is left for the diagnosis
    }
    std::vector<double> angles;
    double angle = 0.0, void_ratio = 0.0;
    for (const Truth& t : runs) {
      angles.push_back(t.angle + angle_noise(rng));
      angle += angles.back() / experiments;
      void_ratio += (t.void_ratio + void_noise(rng)) / experiments;
    }
    double variance = 0.0;  // sample variance of the measured angles
    for (double a : angles) variance += std::pow(a - angle, 2) / std::max(1, experiments - 1);
    const double sigma = std::max(1.0, std::sqrt(variance / experiments));
    out << name << "," << c.gravity << "," << c.size_scale << "," << angle << "," << sigma << "," << void_ratio
        << ",0.02\n";
  }
  out.close();
  EXPECT_TRUE(out) << "could not write " << csv;
  return csv;
}

std::string diagnose(const fs::path& csv, const fs::path& report, int repeats = 1, const std::string& model = "") {
  const fs::path cache = fs::temp_directory_path() / "regolith-diagnose-hidden-cache";
  const auto r =
      run("diagnose " + csv.string() + " --quiet --no-plot --threads 2 --jobs 2 " + kBase + " " + model +
          " --candidates rolling,cohesion,shape --repeats " + std::to_string(repeats) +
          " --grid contact.rolling_friction=0,0.05,0.1,0.2,0.3"
          " --grid contact.cohesion=0,2e-5,4e-5,7e-5,1e-4,1.5e-4,2e-4,3e-4,5e-4 --grid elements=1,10 --out " +
          cache.string() + " --json " + report.string());
  EXPECT_EQ(r.status, 0) << r.output;
  return read_text(report);
}

// The report's top-level keys (a candidate's entry holds keys of the same names).
nlohmann::json parse(const std::string& report) { return nlohmann::json::parse(report); }

void expect_cause(const std::string& text, const std::string& key, double hidden) {
  const nlohmann::json report = parse(text);
  EXPECT_EQ(report["cause"], key) << text;
  ASSERT_TRUE(report["fitted_interval"].contains(key)) << text;
  const double low = report["fitted_interval"][key][0], high = report["fitted_interval"][key][1];
  EXPECT_LE(low, hidden) << text;
  EXPECT_GE(high, hidden) << text;
  EXPECT_GT(report["gain"].get<double>(), 2.0) << text;
  EXPECT_GT(report["held_out_gain"].get<double>(), 1.0) << text;  // also better than the baseline held out
}

std::array<double, 2> interval_of(const std::string& text, const std::string& key) {
  const nlohmann::json report = parse(text);
  if (!report["fitted_interval"].contains(key)) return {0.0, 0.0};
  return {report["fitted_interval"][key][0].get<double>(), report["fitted_interval"][key][1].get<double>()};
}

}  // namespace

TEST(DiagnoseHidden, FindsHiddenRollingResistance) {
  std::mt19937_64 rng(11);
  const double hidden = std::uniform_real_distribution<double>(0.1, 0.25)(rng);
  const fs::path dir = scratch("diagnose-rolling");
  const auto report = diagnose(make_measured(dir, "--set contact.rolling_friction=" + std::to_string(hidden), rng),
                               dir / "REPORT.json");
  expect_cause(report, "contact.rolling_friction", hidden);
  const auto [low, high] = interval_of(report, "contact.rolling_friction");
  EXPECT_LT(high - low, 0.29) << "vacuous interval";
}

TEST(DiagnoseHidden, FindsHiddenCohesion) {
  std::mt19937_64 rng(22);
  // Cohesion with a neck (contact.cohesion_range 0.1 R*), which captures slow
  // grains; the neck is part of the model under diagnosis, only w is hidden.
  // From 3e-5 J/m^2 the effect stands out of the scatter where the Bond number
  // is largest; up to 1.5e-4 no case stands as a block (docs/diagnosis.md).
  const std::string neck = "--set contact.cohesion_range=0.1";
  const double hidden = std::exp(std::uniform_real_distribution<double>(std::log(3e-5), std::log(1.5e-4))(rng));
  const fs::path dir = scratch("diagnose-cohesion");
  const auto report = diagnose(
      make_measured(dir, neck + " --set contact.cohesion=" + std::to_string(hidden), rng, kGravitiesAndSizes, 3),
      dir / "REPORT.json", 3, neck);
  expect_cause(report, "contact.cohesion", hidden);
  const auto [low, high] = interval_of(report, "contact.cohesion");
  EXPECT_LT(high / std::max(low, 3e-6), 50.0) << "vacuous interval";
}

TEST(DiagnoseHidden, FindsHiddenClumpShape) {
  std::mt19937_64 rng(33);
  const fs::path dir = scratch("diagnose-shape");
  const auto report = diagnose(make_measured(dir, "--set elements=10", rng), dir / "REPORT.json");
  expect_cause(report, "elements", 10.0);
}

TEST(DiagnoseHidden, ControlWithoutEffectComesBackNone) {
  std::mt19937_64 rng(44);
  const fs::path dir = scratch("diagnose-control");
  const auto report = diagnose(make_measured(dir, "", rng), dir / "REPORT.json");
  EXPECT_EQ(parse(report)["cause"], "none") << report;
}
