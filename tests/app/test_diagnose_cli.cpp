// `regolith diagnose` as a user runs it, on tiny specimens (40 spheres, 50 ms):
// bad input is refused before any run; a good CSV gives a REPORT.json with every
// key the docs promise, consistent with itself, and a second diagnosis of the
// same data reuses every run from the cache. Whether it finds the right cause is
// the `diagnosis` label's job (test_diagnose_hidden.cpp).
#include "cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>

using namespace regolith::test;

TEST(DiagnoseCli, BadInputExitsNonzeroNamingTheFieldAndStartsNoRun) {
  const fs::path dir = scratch("diagnose-bad");
  const fs::path csv = dir / "measured.csv";
  struct Case {
    std::string csv_text, args, expect;
  };
  for (const Case& c : {Case{"case,slope_angle_deg\na,xyz\n", "", "slope_angle_deg: 'xyz' is not a number"},
                        Case{"case,gravity\na,9.81\n", "", "no 'slope_angle_deg' column"},
                        Case{"case,slope_angle_deg\na,30,1\n", "", "3 fields, the header has 2"},
                        Case{"case,slope_angle_deg\na,30\n", "--candidates bogus", "unknown candidate 'bogus'"},
                        Case{"case,slope_angle_deg\na,30\n", "--grid contact.cohesion=0,abc", "'abc' is not a number"},
                        Case{"case,slope_angle_deg\na,30\n", "--budget 3", "--budget: the diagnosis needs"},
                        Case{"case,contact.bogus,slope_angle_deg\na,1,30\n", "", "contact.bogus"}}) {
    std::ofstream(csv) << c.csv_text;
    const auto r = run("diagnose " + csv.string() + " --quiet " + c.args + " --out " + (dir / "out").string());
    EXPECT_NE(r.status, 0) << c.csv_text;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "REPORT.json")) << c.csv_text;
  }
}

TEST(DiagnoseCli, ReportHoldsEveryKeyAndASecondRunReusesTheCache) {
  const fs::path dir = scratch("diagnose-report");
  const fs::path csv = dir / "measured.csv";
  std::ofstream(csv) << "case,gravity,slope_angle_deg,sigma_slope_angle_deg\nearth,9.81,30,1\nmoon,1.62,30,1\n";
  const std::string args = "diagnose " + csv.string() +
                           " --no-plot --threads 2 --set grains=40 --set elements=1 --set rest.min_time=0.03"
                           " --set max_time=0.05 --candidates rolling,cohesion --grid contact.rolling_friction=0,0.3"
                           " --grid contact.cohesion=0,3e-4 --out " +
                           (dir / "out").string();
  const auto first = run(args);
  ASSERT_EQ(first.status, 0) << first.output;
  const nlohmann::json report = nlohmann::json::parse(read_text(dir / "out" / "REPORT.json"));
  for (const char* key : {"baseline_rmse_deg", "significant", "cause", "fitted", "fitted_interval", "extended_rmse_deg",
                          "gain", "held_out_gain", "candidates", "cases", "indistinguishable_from_cause"})
    EXPECT_TRUE(report.contains(key)) << key;
  EXPECT_TRUE(report["significant"].is_boolean());
  EXPECT_TRUE(report["indistinguishable_from_cause"].is_array());
  ASSERT_EQ(report["cases"].size(), 2u);
  for (const char* name : {"rolling", "cohesion"}) {
    const auto& c = report["candidates"][name];
    const double low = c["interval"][0], high = c["interval"][1], value = c["fitted"];
    EXPECT_LE(low, value) << name;
    EXPECT_LE(value, high) << name;
    EXPECT_GE(c["rmse_held_out_deg"].get<double>(), 0.0) << name;
  }
  const std::string cause = report["cause"];
  if (cause == "none") {
    EXPECT_EQ(report["gain"].get<double>(), 1.0);
    EXPECT_TRUE(report["fitted"].empty());
  } else {
    EXPECT_TRUE(report["fitted"].contains(cause)) << cause;
    EXPECT_NEAR(report["gain"].get<double>(),
                report["baseline_rmse_deg"].get<double>() / report["extended_rmse_deg"].get<double>(), 1e-9);
  }

  // Same data again: every run comes from the cache, and the report is the same.
  const auto second = run(args);
  ASSERT_EQ(second.status, 0) << second.output;
  std::size_t runs = 0, reused = 0;
  const auto at = second.output.find("REPORT.json (");
  ASSERT_NE(at, std::string::npos) << second.output;
  ASSERT_EQ(std::sscanf(second.output.c_str() + at, "REPORT.json (%zu runs, %zu reused", &runs, &reused), 2)
      << second.output;
  EXPECT_GE(reused, runs) << second.output;
  EXPECT_EQ(nlohmann::json::parse(read_text(dir / "out" / "REPORT.json"))["candidates"], report["candidates"]);
}
