// Scenario files for `regolith run`: a TOML description of a hand-made set-up
// (spheres from a CSV file, planes and plates, periodic axes, contact law), with
// `key=value` overrides from the command line. Every key is documented in
// docs/scenario-run.md; an unknown key or a bad value is an error naming the
// file and the key.
#pragma once

#include "engine/parameters.hpp"
#include "engine/scenario_error.hpp"
#include "engine/simulation.hpp"
#include "kernels/wall.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace regolith {

struct PeriodicSpan {
  int axis = 0;
  double lo = 0.0;
  double hi = 0.0;
};

struct RunScenario {
  std::filesystem::path file;  // the scenario file; relative paths are relative to it
  SimulationParams params;
  double duration = 0.0;            // s
  double density = 2700.0;          // kg/m^3
  std::filesystem::path particles;  // CSV of spheres
  std::vector<Wall> walls;
  std::vector<PeriodicSpan> periodic;
  std::filesystem::path final_state;  // empty: not written
};

/// Parses the file and applies overrides of the form "key=value" (value in
/// TOML syntax; a bare word is taken as a string; array entries by index,
/// e.g. "boundary.1.remove_at=0.05").
RunScenario load_run_scenario(const std::filesystem::path& file, const std::vector<std::string>& overrides);

/// Builds (but does not initialize) the simulation the scenario describes.
Simulation build_run_simulation(const RunScenario& scenario);

}  // namespace regolith
