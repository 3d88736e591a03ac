// The regolith command-line tool: `regolith demo` and `regolith run`.
#include "apps/commands.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  CLI::App app{"regolith: image-based DEM of granular soils with rigid clumps of spheres"};
  app.require_subcommand(1);
  regolith::CommonOptions common;
  app.add_option("--threads", common.threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
  app.add_flag("--quiet", common.quiet, "no progress lines");

  regolith::DemoOptions demo;
  auto* demo_cmd = app.add_subcommand("demo", "settle and collapse a small built-in column of spheres and clumps");
  demo_cmd->add_option("--out", demo.out, "output directory")->capture_default_str();
  demo_cmd->add_option("--spheres", demo.spheres, "number of spheres")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  demo_cmd->add_option("--clumps", demo.clumps, "number of 2-3 sphere clumps")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  demo_cmd->add_option("--seed", demo.seed, "random seed")->capture_default_str();
  demo_cmd->add_option("--threads", common.threads, "worker threads (default: all cores)");
  demo_cmd->add_flag("--quiet", common.quiet, "no progress lines");

  std::filesystem::path scenario;
  std::vector<std::string> overrides;
  auto* run_cmd = app.add_subcommand("run", "run a scenario file (TOML) of spheres, boundaries and periodic axes");
  run_cmd->add_option("SCENARIO", scenario, "scenario file (.toml)")->required()->check(CLI::ExistingFile);
  run_cmd->add_option("--set", overrides, "override a scenario key: --set contact.kn=20 (repeatable)");
  run_cmd->add_option("--threads", common.threads, "worker threads (default: all cores)");
  run_cmd->add_flag("--quiet", common.quiet, "no progress lines");

  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // keep stdout and the stderr progress lines in order
  CLI11_PARSE(app, argc, argv);
  try {
    if (*demo_cmd) return regolith::demo_command(demo, common);
    if (*run_cmd) return regolith::run_command(scenario, overrides, common);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "regolith: error: %s\n", e.what());
    return 1;
  }
  return 2;
}
