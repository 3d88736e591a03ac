#include "apps/commands.hpp"
#include "apps/progress.hpp"
#include "engine/particle_csv.hpp"
#include "engine/run_scenario.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace regolith {

int run_command(const std::filesystem::path& scenario_file, const std::vector<std::string>& overrides,
                const CommonOptions& common) {
  RunScenario scenario = load_run_scenario(scenario_file, overrides);
  scenario.params.threads = common.threads;
  Simulation sim = build_run_simulation(scenario);
  sim.initialize();
  std::printf("regolith run: %s\n", scenario_file.string().c_str());
  std::printf("  %zu spheres, %zu boundaries, %zu periodic axes, %d threads\n", sim.elements().size(),
              sim.walls().size(), scenario.periodic.size(), Executor(common.threads).threads());
  std::printf("  time step %.3g s (stability limit %.3g s), duration %.4g s\n", scenario.params.time_step,
              sim.stability().time_step, scenario.duration);

  const auto steps = static_cast<std::uint64_t>(std::llround(scenario.duration / scenario.params.time_step));
  Progress progress(scenario.duration, common.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  while (sim.steps_done() < steps) {
    sim.step(std::min<std::uint64_t>(1000, steps - sim.steps_done()));
    progress.update(sim.time(), sim.steps_done(), sim.kinetic_energy());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("  done: %llu steps, %llu contact-list rebuilds, %.2f s wall, %.3g element-steps/s\n",
              static_cast<unsigned long long>(sim.steps_done()), static_cast<unsigned long long>(sim.rebuilds()), wall,
              wall > 0 ? static_cast<double>(sim.elements().size() * sim.steps_done()) / wall : 0.0);
  std::printf("  final kinetic energy %.4g J, %zu touching pairs\n", sim.kinetic_energy(), sim.touching_pairs());
  if (!scenario.final_state.empty()) {
    write_state_csv(scenario.final_state, sim);
    std::printf("  wrote %s\n", scenario.final_state.string().c_str());
  }
  return 0;
}

}  // namespace regolith
