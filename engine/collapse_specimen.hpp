// Builds the collapse test's specimen from a scenario: grains drawn from the
// grain library (duplicated as needed, random orientations, all seeded), sized
// so that the requested number fills the nominal specimen, placed without
// overlap in a column between the floor, the back wall (x = 0) and the gate
// (x = width), periodic front to back (y). With floor "full", a layer of fixed
// spheres lines the floor under and beyond the column. The simulation is built
// and initialized; nothing has run yet.
#pragma once

#include "engine/collapse_scenario.hpp"
#include "engine/simulation.hpp"

#include <filesystem>
#include <memory>
#include <vector>

namespace regolith {

struct CollapseSpecimen {
  std::unique_ptr<Simulation> sim;
  std::size_t gate_wall = 0;                      // index of the gate in sim->walls()
  std::size_t grains = 0;                         // specimen grains: clumps [0, grains)
  std::size_t floor_spheres = 0;                  // fixed floor layer: clumps [grains, grains + floor_spheres)
  double width = 0.0, height = 0.0, depth = 0.0;  // m, nominal specimen
  double floor_length = 0.0;                      // m, grains past x = floor_length are frozen
  double grain_scale = 0.0;                       // library lengths were multiplied by this
  double mean_diameter = 0.0;                     // m, mean equivalent diameter of the specimen's grains
  double solid_volume = 0.0;                      // m^3, of the specimen's grains
  double clump_volume = 0.0;                      // m^3, of their clumps (union of spheres; the same for spheres)
  double energy_scale = 0.0;                      // J, sum over grains of m g d: the reference of the rest criteria
  double mean_mass = 0.0;                         // kg
  std::vector<std::size_t> library_index;         // per specimen grain, which library entry it copies
  std::string library_source;                     // the library file, or "builtin (...)"
  double library_mean_surface_error = 0.0;        // mean Es of the entries used
};

/// Where the built-in library is cached: $REGOLITH_CACHE, else $XDG_CACHE_HOME/regolith,
/// else ~/.cache/regolith, else the temporary directory.
std::filesystem::path default_cache_directory();

/// Throws ScenarioError naming the key for a scenario that cannot be built, and
/// SetupError from the engine for an unstable one.
CollapseSpecimen build_collapse_specimen(const CollapseScenario& scenario, int threads);

}  // namespace regolith
