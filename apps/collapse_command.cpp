// `regolith collapse` and `regolith sweep`: the paper's collapse test, one run or
// a grid of runs over scenario keys (docs/collapse.md).
#include "apps/collapse_job.hpp"
#include "apps/commands.hpp"
#include "engine/atomic_file.hpp"

#include <cstdio>

namespace regolith {

CollapseScenario resolve_collapse_scenario(const std::filesystem::path& file, std::string preset,
                                           const std::vector<std::string>& overrides) {
  if (file.empty() && preset.empty()) preset = "paper";
  return load_collapse_scenario(file, preset, overrides);
}

int collapse_command(const CollapseOptions& o, const CommonOptions& common) {
  CollapseJob job;
  job.out = o.out;
  job.checkpoint_every = o.checkpoint_every;
  job.threads = common.threads;
  job.quiet = common.quiet;
  job.plot = !o.no_plot;
  job.timing = o.timing;
  if (!o.resume.empty()) {
    if (!o.scenario.empty() || !o.preset.empty() || !o.overrides.empty())
      throw ScenarioError("--resume: the run's own scenario.toml is used; give no SCENARIO, --preset or --set");
    job.out = o.resume;
    job.resume = true;
    job.scenario = scenario_of_run(o.resume);
  } else {
    job.scenario = resolve_collapse_scenario(o.scenario, o.preset, o.overrides);
  }
  if (!common.quiet) std::printf("regolith collapse: output in %s\n", job.out.string().c_str());
  const nlohmann::json result = run_collapse_job(job);
  if (!o.json.empty()) {
    write_file_atomically(o.json, [&](std::ostream& out) { out << result.dump(2) << "\n"; });
  }
  if (!common.quiet) {
    std::printf("wrote %s/{RESULT.json, profile.csv, final_state.csv, heap.png, snapshots.xdmf, scenario.toml}%s%s\n",
                job.out.string().c_str(), o.json.empty() ? "" : " and ", o.json.string().c_str());
    std::printf("ParaView: open %s/snapshots.xdmf, apply Glyph (Sphere, scale by radius x 2)\n",
                job.out.string().c_str());
  }
  return 0;
}

}  // namespace regolith
