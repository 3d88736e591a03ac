// `regolith diagnose` must find an effect hidden in data. Each test makes
// "measured" data by running regolith with an extension switched on at a value
// drawn from a seeded range (or none, for the control), adds noise, keeps only
// the CSV, and hands it to `diagnose`, which must name the hidden cause, give an
// interval that holds the hidden value without spanning the whole grid, and a
// gain above a stated bound; the control must come back "none". Small specimens;
// these run behind the ctest label `diagnosis` (minutes, not seconds).
#include "cli_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace regolith::test;

namespace {

const std::string kBase = "--set grains=60 --set elements=1 --set rest.min_time=0.05 --set max_time=0.15";

double run_angle(const std::string& sets, const fs::path& dir) {
  const auto r = run("collapse --quiet --no-plot " + kBase + " " + sets + " --out " + dir.string());
  EXPECT_EQ(r.status, 0) << r.output;
  const std::string json = read_text(dir / "RESULT.json");
  const auto at = json.find("\"slope_angle_fit_deg\":");
  return std::stod(json.substr(json.find_first_not_of(' ', at + 22)));
}

struct Hidden {
  std::string key;  // empty: no hidden effect
  double value = 0.0;
};

// Two cases at Earth and lunar gravity: cohesion matters more where grains weigh less.
fs::path make_measured(const fs::path& dir, const Hidden& hidden, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 0.5);
  const fs::path csv = dir / "measured.csv";
  std::ofstream out(csv);
  out << "case,gravity,slope_angle_deg,sigma_slope_angle_deg\n";
  for (const char* g : {"9.81", "1.62"}) {
    const std::string effect = hidden.key.empty() ? "" : " --set " + hidden.key + "=" + std::to_string(hidden.value);
    const double angle =
        run_angle("--set gravity=" + std::string(g) + " --set seed=1001" + effect, dir / ("truth-g" + std::string(g)));
    out << "g" << g << "," << g << "," << angle + noise(rng) << ",0.5\n";
  }
  out.close();
  for (const char* g : {"9.81", "1.62"}) fs::remove_all(dir / ("truth-g" + std::string(g)));  // no trace of the truth
  return csv;
}

std::string diagnose(const fs::path& csv, const fs::path& dir) {
  const auto r = run("diagnose " + csv.string() + " --quiet --no-plot " + kBase +
                     " --candidates rolling,cohesion --repeats 2 --grid contact.rolling_friction=0,0.1,0.3"
                     " --grid contact.cohesion=0,3e-5,1e-4,3e-4 --out " +
                     dir.string());
  EXPECT_EQ(r.status, 0) << r.output;
  return read_text(dir / "REPORT.json");
}

double number_after(const std::string& json, const std::string& anchor) {
  const auto at = json.find(anchor);
  EXPECT_NE(at, std::string::npos) << anchor;
  const auto start = json.find_first_of("-0123456789", at + anchor.size());
  return std::stod(json.substr(start));
}

}  // namespace

TEST(DiagnoseHidden, FindsHiddenCohesion) {
  std::mt19937_64 rng(20261212);
  const double hidden = std::uniform_real_distribution<double>(6e-5, 2e-4)(rng);
  const fs::path dir = scratch("diagnose-cohesion");
  const fs::path csv = make_measured(dir, {"contact.cohesion", hidden}, rng);
  const std::string report = diagnose(csv, dir / "out");
  EXPECT_NE(report.find("\"cause\": \"contact.cohesion\""), std::string::npos) << report;
  const auto interval = report.find("\"fitted_interval\"");
  ASSERT_NE(interval, std::string::npos);
  const double low = number_after(report.substr(interval), "[");
  const double high = number_after(report.substr(report.find(',', report.find('[', interval))), ",");
  EXPECT_LE(low, hidden);
  EXPECT_GE(high, hidden);
  EXPECT_LT(high / std::max(low, 1e-6), 30.0) << "interval spans the whole grid";
  EXPECT_GT(number_after(report, "\"gain\":"), 2.0);
}

TEST(DiagnoseHidden, ControlWithoutEffectComesBackNone) {
  std::mt19937_64 rng(7);
  const fs::path dir = scratch("diagnose-control");
  const fs::path csv = make_measured(dir, {}, rng);
  const std::string report = diagnose(csv, dir / "out");
  EXPECT_NE(report.find("\"cause\": \"none\""), std::string::npos) << report;
}
