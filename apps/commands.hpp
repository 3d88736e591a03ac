// The regolith tool's subcommands; each returns the process exit status.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace regolith {

struct CommonOptions {
  int threads = 0;
  bool quiet = false;
};

int run_command(const std::filesystem::path& scenario, const std::vector<std::string>& overrides,
                const CommonOptions& common);

struct DemoOptions {
  std::filesystem::path out = "regolith-demo";
  int spheres = 300;
  int clumps = 80;
  double settle_time = 0.03;  // s, gate removed here
  double end_time = 0.10;     // s
  unsigned seed = 1;
};

int demo_command(const DemoOptions& demo, const CommonOptions& common);

}  // namespace regolith
