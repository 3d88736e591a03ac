// The collapse scenario reader: the paper preset holds Table 3 in SI; every key
// can be set from the command line; unknown keys and bad values are refused with
// the key in the message; the resolved keys fed back reproduce the scenario.
#include "engine/collapse_scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace regolith::test {
namespace {

std::string error_of(const std::vector<std::string>& overrides, const std::string& preset = "paper") {
  try {
    load_collapse_scenario({}, preset, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(CollapseScenario, PaperPresetIsTable3InSI) {
  const CollapseScenario s = load_collapse_scenario({}, "paper", {});
  EXPECT_EQ(s.grains, 600u);
  EXPECT_EQ(s.elements, 10);
  EXPECT_DOUBLE_EQ(s.density, 2700.0);
  EXPECT_DOUBLE_EQ(s.params.contact.kn, 10.0);
  EXPECT_DOUBLE_EQ(s.params.contact.kt, 2.5);
  EXPECT_DOUBLE_EQ(s.params.contact.cn, 1.0e-5);
  EXPECT_DOUBLE_EQ(s.params.contact.ct, 0.5e-5);
  EXPECT_NEAR(s.params.contact.friction, 0.5095, 1e-4);
  EXPECT_DOUBLE_EQ(s.params.time_step, 1.0e-6);
  EXPECT_DOUBLE_EQ(s.gravity, 9.81);
  EXPECT_DOUBLE_EQ(s.rest_min_time, 0.2);
  EXPECT_EQ(s.floor, FloorKind::column);
  EXPECT_DOUBLE_EQ(load_collapse_scenario({}, "lunar", {}).gravity, 1.62);
}

TEST(CollapseScenario, EveryKeyCanBeSet) {
  const CollapseScenario s = load_collapse_scenario({}, "paper",
                                                    {"grains=3000",
                                                     "elements=1",
                                                     "size_scale=2",
                                                     "seed=7",
                                                     "gravity=1.62",
                                                     "density=3100",
                                                     "time_step=5e-7",
                                                     "max_time=2",
                                                     "contact.kn=20",
                                                     "contact.kt=5",
                                                     "contact.cn=2e-5",
                                                     "contact.ct=1e-5",
                                                     "contact.friction_deg=35",
                                                     "contact.restitution=0.5",
                                                     "contact.stiffness_scale=10",
                                                     "contact.rolling_friction=0.1",
                                                     "contact.cohesion=1e-4",
                                                     "contact.cohesion_range=0.2",
                                                     "specimen.width=2e-3",
                                                     "specimen.height=3e-3",
                                                     "specimen.depth=0.4e-3",
                                                     "specimen.solid_fraction=0.55",
                                                     "floor.kind=full",
                                                     "floor.length=8e-3",
                                                     "rest.kinetic_energy=1e-7",
                                                     "rest.min_time=0.3",
                                                     "settle.kinetic_energy=1e-4",
                                                     "settle.max_time=0.4",
                                                     "output.snapshot_every=0.01",
                                                     "output.profile_bin=1e-4",
                                                     "neighbor.skin=1e-5"});
  EXPECT_EQ(s.grains, 3000u);
  EXPECT_EQ(s.elements, 1);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_DOUBLE_EQ(s.size_scale, 2.0);
  EXPECT_DOUBLE_EQ(s.gravity, 1.62);
  EXPECT_DOUBLE_EQ(s.density, 3100.0);
  EXPECT_DOUBLE_EQ(s.params.time_step, 5e-7);
  EXPECT_DOUBLE_EQ(s.params.contact.kn, 20.0);
  EXPECT_NEAR(s.params.contact.friction, std::tan(35.0 * std::numbers::pi / 180.0), 1e-15);
  EXPECT_DOUBLE_EQ(s.restitution, 0.5);
  EXPECT_DOUBLE_EQ(s.stiffness_scale, 10.0);
  EXPECT_DOUBLE_EQ(s.params.contact.rolling_friction, 0.1);
  EXPECT_DOUBLE_EQ(s.params.contact.cohesion, 1e-4);
  EXPECT_DOUBLE_EQ(s.params.contact.cohesion_range, 0.2);
  EXPECT_DOUBLE_EQ(s.width, 2e-3);
  EXPECT_DOUBLE_EQ(s.depth, 0.4e-3);
  EXPECT_EQ(s.floor, FloorKind::full);
  EXPECT_DOUBLE_EQ(s.floor_length, 8e-3);
  EXPECT_DOUBLE_EQ(s.rest_min_time, 0.3);
  EXPECT_DOUBLE_EQ(s.snapshot_every, 0.01);
  EXPECT_DOUBLE_EQ(s.params.skin, 1e-5);
}

TEST(CollapseScenario, BadInputNamesTheKey) {
  EXPECT_NE(error_of({"contact.kn=-1"}).find("contact.kn"), std::string::npos);
  EXPECT_NE(error_of({"contact.stiffness=1"}).find("contact.stiffness: unknown key"), std::string::npos);
  EXPECT_NE(error_of({"grains=2.5"}).find("grains: must be a whole number"), std::string::npos);
  EXPECT_NE(error_of({"floor.kind=bumpy"}).find("floor.kind"), std::string::npos);
  EXPECT_NE(error_of({"contact.restitution=1.5"}).find("contact.restitution"), std::string::npos);
  EXPECT_NE(error_of({"contact.cohesion_range=2"}).find("contact.cohesion_range"), std::string::npos);
  EXPECT_NE(error_of({"contact.friction_deg=95"}).find("contact.friction_deg"), std::string::npos);
  EXPECT_NE(error_of({"rest.min_time=3"}).find("rest.min_time"), std::string::npos);
  EXPECT_NE(error_of({"time_step=abc"}).find("time_step: must be a number"), std::string::npos);
  EXPECT_NE(error_of({}, "mars").find("unknown preset 'mars'"), std::string::npos);
}

TEST(CollapseScenario, FileKeysOverridePresetAndErrorsNameTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / "regolith-collapse-scenario";
  std::filesystem::create_directories(dir);
  const auto file = dir / "s.toml";
  std::ofstream(file) << "grains = 120\n[contact]\nfriction_deg = 20.0\n";
  const CollapseScenario s = load_collapse_scenario(file, "paper", {"grains=130"});
  EXPECT_EQ(s.grains, 130u);  // --set beats the file
  EXPECT_NEAR(s.params.contact.friction, std::tan(20.0 * std::numbers::pi / 180.0), 1e-15);
  EXPECT_DOUBLE_EQ(s.params.contact.kn, 10.0);  // from the preset
  std::ofstream(file) << "[contact]\nkn = \"stiff\"\n";
  try {
    load_collapse_scenario(file, "", {});
    FAIL() << "accepted a string for contact.kn";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("contact.kn"), std::string::npos) << e.what();
  }
}

TEST(CollapseScenario, ResolvedKeysReproduceTheScenario) {
  const CollapseScenario a =
      load_collapse_scenario({}, "paper", {"grains=77", "contact.friction_deg=33.3", "floor.kind=smooth"});
  std::vector<std::string> overrides;
  for (const auto& [k, v] : collapse_keys(a)) overrides.push_back(k + "=" + v);
  const CollapseScenario b = load_collapse_scenario({}, "", overrides);
  EXPECT_EQ(collapse_keys(a), collapse_keys(b));
  EXPECT_EQ(a.params.contact.friction, b.params.contact.friction);  // bitwise: the run must not change
}

// The neck's reach is listed only where it acts, so that runs without cohesion
// keep their keys (and their run-cache hash) whether or not a reach is set.
TEST(CollapseScenario, CohesionRangeIsListedOnlyWithCohesion) {
  auto listed = [](const std::vector<std::string>& sets) {
    for (const auto& [k, v] : collapse_keys(load_collapse_scenario({}, "paper", sets)))
      if (k == "contact.cohesion_range") return true;
    return false;
  };
  EXPECT_FALSE(listed({}));
  EXPECT_FALSE(listed({"contact.cohesion_range=0.1"}));
  EXPECT_EQ(collapse_keys(load_collapse_scenario({}, "paper", {"contact.cohesion_range=0.1"})),
            collapse_keys(load_collapse_scenario({}, "paper", {})));
  EXPECT_TRUE(listed({"contact.cohesion_range=0.1", "contact.cohesion=1e-4"}));
}

}  // namespace
}  // namespace regolith::test
