// One collapse run as the tool does it, shared by `collapse`, `sweep` and `demo`:
// writes the resolved scenario, snapshots, checkpoints, the surface profile, the
// final state, the heap plot and RESULT.json into one directory, and returns
// the result as JSON (the RESULT.json keys are listed in docs/collapse.md).
#pragma once

#include "engine/collapse_scenario.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace regolith {

struct CollapseJob {
  CollapseScenario scenario;
  std::filesystem::path out = "collapse-out";
  double checkpoint_every = 0.0;  // s simulated; 0: none
  bool resume = false;            // continue from out/checkpoint.bin
  int threads = 0;
  bool quiet = false;
  bool plot = true;
  bool timing = false;             // progress lines also give the step's wall time by part
  std::string label = "collapse";  // prefix of the progress lines
};

/// Throws ScenarioError / SetupError / std::runtime_error with a message naming the key or file.
nlohmann::json run_collapse_job(const CollapseJob& job);

/// The RESULT.json of a finished run of exactly this job's scenario in job.out,
/// if there is one (what sweeps and diagnoses reuse instead of running again).
std::optional<nlohmann::json> finished_result(const CollapseJob& job);

/// The scenario of a run directory (its scenario.toml), for --resume.
CollapseScenario scenario_of_run(const std::filesystem::path& dir);

/// Every resolved key as JSON (numbers as numbers, strings as strings).
nlohmann::json parameters_json(const CollapseScenario& s);

}  // namespace regolith
