// Running the collapse test: settle the specimen under gravity until its kinetic
// energy has died down, fix the grains on the floor under the column (floor
// "column", the paper's "fixing a certain number of lower grains"), remove the
// gate and let the column flow until it is at rest (kinetic-energy criterion, and
// at least rest.min_time after the gate opened), then measure the heap. Optional
// snapshots (HDF5 + XDMF) and checkpoints; a run resumed from its checkpoint ends
// bitwise identical to one that was never interrupted, because every decision
// (settled, gate, rest, snapshot, checkpoint) is taken at a fixed step schedule
// from the simulated state alone.
#pragma once

#include "engine/collapse_scenario.hpp"
#include "engine/collapse_specimen.hpp"
#include "engine/heap_profile.hpp"
#include "engine/snapshot_writer.hpp"
#include "engine/step_timings.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace regolith {

enum class CollapsePhase { settling = 0, flowing = 1, done = 2 };

struct CollapseStatus {
  CollapsePhase phase;
  double time;        // s since the start
  double since_gate;  // s since the gate opened (0 while settling)
  std::uint64_t steps;
  double kinetic_energy;  // J, translational (what the criteria use)
  double energy_ratio;    // KE / (sum m g d), what the settle and rest criteria compare
};

struct CollapseOutputs {
  std::filesystem::path dir;                            // snapshots/ and snapshots.xdmf go here; empty: none
  double checkpoint_every = 0.0;                        // s simulated; 0: no checkpoints
  std::filesystem::path checkpoint_file;                // default dir/checkpoint.bin
  std::function<void(const CollapseStatus&)> progress;  // called at every check
};

struct CollapseResult {
  double slope_angle_deg = 0.0;      // the paper's rule
  double slope_angle_fit_deg = 0.0;  // least-squares line
  SlopeMeasure slope;
  HeapProfile profile;
  double initial_void_ratio = 0.0;         // settled column, grain (CT) volumes as the solid
  double initial_void_ratio_clumps = 0.0;  // the same with the clumps' own volumes
  double settled_height = 0.0;             // m, mean surface of the settled column
  double settle_time = 0.0;                // s, when the gate opened
  double time_to_rest = 0.0;               // s after the gate opened
  bool at_rest = false;                    // false: max_time ran out first
  std::uint64_t steps = 0;
  double wall_seconds = 0.0;  // including the part before a resume
  std::size_t fixed_grains = 0;
  std::size_t escaped_grains = 0;  // rolled past floor.length and frozen there
  std::size_t grains = 0;
  std::size_t spheres_total = 0;  // elements in the run, floor layer included
  std::uint64_t rebuilds = 0;
  StepTimings step_timings;  // this process's steps only, after a resume
  double final_kinetic_energy = 0.0;
  std::vector<SnapshotEntry> snapshots;
  bool resumed = false;
};

class CollapseRun {
 public:
  CollapseRun(CollapseScenario scenario, int threads);

  /// Continues from a checkpoint written by a run of the same scenario; throws
  /// std::runtime_error if the file is of another scenario.
  void resume_from(const std::filesystem::path& checkpoint_file);

  CollapseResult run(const CollapseOutputs& outputs);

  const CollapseSpecimen& specimen() const { return specimen_; }
  const CollapseScenario& scenario() const { return scenario_; }
  /// The resolved scenario as TOML text (what a checkpoint must match).
  std::string scenario_text() const;

 private:
  struct Book {
    CollapsePhase phase = CollapsePhase::settling;
    double gate_time = 0.0;
    double fall_time = 0.0;
    double next_snapshot = 0.0;  // index of the next periodic snapshot
    double wall_before = 0.0;
    double time_to_rest = 0.0;
    bool at_rest = false;
    std::size_t fixed_grains = 0;
    std::size_t escaped_grains = 0;
    double void_ratio = 0.0, void_ratio_clumps = 0.0, settled_height = 0.0;
  };
  void open_gate();
  void freeze_escaped();
  std::map<std::string, double> book_numbers() const;

  CollapseScenario scenario_;
  CollapseSpecimen specimen_;
  Book book_;
  std::vector<SnapshotEntry> snapshots_;
  bool resumed_ = false;
};

}  // namespace regolith
