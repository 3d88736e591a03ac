// The regolith tool's subcommands; each returns the process exit status.
#pragma once

#include "engine/collapse_scenario.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace regolith {

struct CommonOptions {
  int threads = 0;
  bool quiet = false;
};

/// A collapse scenario from a file and/or preset ("paper" when neither is given) and overrides.
CollapseScenario resolve_collapse_scenario(const std::filesystem::path& file, std::string preset,
                                           const std::vector<std::string>& overrides);

int run_command(const std::filesystem::path& scenario, const std::vector<std::string>& overrides,
                const CommonOptions& common);

struct DemoOptions {
  std::filesystem::path out = "regolith-demo";
  std::size_t phantom_size = 160;   // voxels along each axis of the synthetic CT
  std::size_t sphere_grains = 300;  // collapse with spheres
  std::size_t clump_grains = 150;   // collapse with ten-sphere clumps
  unsigned seed = 1;
};

int demo_command(const DemoOptions& demo, const CommonOptions& common);

struct CollapseOptions {
  std::filesystem::path scenario;  // empty: none
  std::string preset;              // empty with no scenario: "paper"
  std::vector<std::string> overrides;
  std::filesystem::path out = "collapse-out";
  std::filesystem::path json;
  double checkpoint_every = 0.0;
  std::filesystem::path resume;
  bool no_plot = false;
  bool timing = false;
};

int collapse_command(const CollapseOptions& options, const CommonOptions& common);

struct SweepOptions {
  std::filesystem::path scenario;
  std::string preset;
  std::vector<std::string> overrides;
  std::vector<std::string> vary;  // "key=v1,v2,..."
  std::filesystem::path out = "sweep-out";
  int jobs = 0;                   // concurrent runs; 0: one per core
  double checkpoint_every = 0.0;  // per run, so an interrupted point resumes
  bool no_plot = false;
};

int sweep_command(const SweepOptions& options, const CommonOptions& common);

struct DiagnoseOptions {
  std::filesystem::path measured;  // MEASURED.csv
  std::filesystem::path scenario;
  std::string preset;
  std::vector<std::string> overrides;
  std::vector<std::string> candidates{"rolling", "cohesion", "shape", "friction"};
  std::vector<std::string> grids;  // "key=v1,v2,..." replaces a candidate's grid
  int budget = 0;                  // most distinct runs; 0: no limit
  int repeats = 2;                 // seeds per case and value
  int jobs = 0;
  std::filesystem::path out = "diagnose-out";
  std::filesystem::path json;
  bool no_plot = false;
};

int diagnose_command(const DiagnoseOptions& options, const CommonOptions& common);

}  // namespace regolith
