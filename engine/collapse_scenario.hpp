// The paper's collapse test as a scenario (Matsushima et al. 2009, Figs. 18-27):
// every key of a collapse run, the built-in presets, and the reader that merges
// preset, scenario file (TOML) and `--set key=value` overrides, in that order.
// Every key is documented in docs/collapse.md; an unknown key or a bad value is
// a ScenarioError naming the file (or "--set") and the key. SI units.
#pragma once

#include "engine/parameters.hpp"
#include "engine/scenario_error.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace regolith {

/// What lies on the floor when the gate opens.
enum class FloorKind {
  column,  // grains touching the floor under the column are fixed (the paper)
  smooth,  // nothing fixed: a smooth frictional plate
  full,    // a layer of fixed grains all along the floor, under and beyond the column
};

struct CollapseScenario {
  std::string preset;  // the preset the keys started from ("" for none)
  std::uint64_t grains = 600;
  int elements = 10;              // spheres per grain; 1: spheres of the grains' equivalent diameters
  std::filesystem::path library;  // LIBRARY.h5; empty: the built-in library
  double size_scale = 1.0;        // multiplies every grain's size and the specimen with it
  std::uint64_t seed = 1;
  double gravity = 9.81;         // m/s^2, downwards (-z)
  double density = 2700.0;       // kg/m^3
  SimulationParams params;       // time step, contact law (contact.*), threads
  double restitution = 0.0;      // > 0: cn from Eq. 2 for the mean grain mass, instead of contact.cn
  double friction_deg = 27.0;    // contact.friction_deg as given (params.contact.friction is its tangent)
  double stiffness_scale = 1.0;  // multiplies kn and kt (the paper's stiffness sweep, Fig. 25)
  double width = 0.0;            // m, specimen (column) width; 0: the paper's 1.0 mm scaled with grains
  double height = 0.0;           // m, nominal settled height; 0: the paper's 1.3 mm scaled with grains
  double depth = 0.0;            // m, periodic depth; 0: the paper's 0.2 mm
  double solid_fraction = 0.6;   // solid share of the nominal specimen the grain sizes are chosen to fill
  FloorKind floor = FloorKind::column;
  /// m, end of the floor: grains that roll past it are frozen there (a sphere on a
  /// smooth floor would roll on for ever) and the "full" floor's fixed layer ends
  /// here; 0: 4 x width.
  double floor_length = 0.0;
  double settle_kinetic_energy = 1.0e-5;  // settled when KE / (sum m g d) falls below this
  double settle_max_time = 0.5;           // s, longest settling before the gate opens anyway
  double rest_kinetic_energy = 1.0e-6;    // at rest when KE / (sum m g d) falls below this
  double rest_min_time = 0.2;             // s after the gate opens (the paper's 0.2 s)
  double max_time = 1.0;                  // s after the gate opens: stop even if not at rest
  double snapshot_every = 0.0;            // s of simulated time between snapshots; 0: only the final
  double profile_bin = 0.0;               // m, surface-profile column width; 0: the mean grain diameter
};

/// A preset by name, as TOML text (what `--preset NAME` starts from).
const std::string* collapse_preset(const std::string& name);
std::vector<std::string> collapse_preset_names();

/// Reads preset, then file (if non-empty), then overrides.
CollapseScenario load_collapse_scenario(const std::filesystem::path& file, const std::string& preset,
                                        const std::vector<std::string>& overrides);

/// Every key of a resolved scenario as (key, value in TOML syntax), sorted; feeding
/// them back as overrides reproduces the scenario exactly.
std::vector<std::pair<std::string, std::string>> collapse_keys(const CollapseScenario& s);

const char* floor_kind_name(FloorKind kind);

}  // namespace regolith
