// `regolith sweep`: the collapse test over a grid of scenario values. Each point
// runs in its own directory (points/<key=value,...>), several at once where the
// cores allow; a point whose RESULT.json exists is skipped, and one with a
// checkpoint resumes, so an interrupted sweep restarted with the same arguments
// finishes only what is missing. Writes sweep.csv, sweep.json and one plot of
// slope angle against each varied key (the paper's Figs. 22 and 24-26).
#include "apps/collapse_job.hpp"
#include "apps/commands.hpp"
#include "apps/plots.hpp"
#include "engine/atomic_file.hpp"
#include "engine/parallel.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <thread>

namespace regolith {
namespace {

struct Axis {
  std::string key;
  std::vector<std::string> values;
};

Axis parse_vary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw ScenarioError("--vary: '" + text + "' must look like key=v1,v2,...");
  Axis a{text.substr(0, eq), {}};
  std::string rest = text.substr(eq + 1);
  for (std::size_t b = 0; b <= rest.size();) {
    const std::size_t e = std::min(rest.find(',', b), rest.size());
    if (e == b) throw ScenarioError("--vary " + a.key + ": empty value in '" + rest + "'");
    a.values.push_back(rest.substr(b, e - b));
    b = e + 1;
  }
  return a;
}

std::string point_name(const std::vector<std::pair<std::string, std::string>>& point) {
  std::string name;
  for (const auto& [k, v] : point) {
    if (!name.empty()) name += ",";
    name += k + "=" + v;
  }
  for (char& c : name)
    if (c == '/' || c == ' ' || c == '"' || c == '\'') c = '_';
  return name;
}

}  // namespace

int sweep_command(const SweepOptions& o, const CommonOptions& common) {
  std::vector<Axis> axes;
  for (const auto& v : o.vary) axes.push_back(parse_vary(v));
  if (axes.empty()) throw ScenarioError("--vary: give at least one key=v1,v2,...");

  // The grid, first axis slowest; every point is resolved (and checked) before any runs.
  std::vector<std::vector<std::pair<std::string, std::string>>> points{{}};
  for (const Axis& a : axes) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& p : points)
      for (const auto& v : a.values) {
        auto q = p;
        q.emplace_back(a.key, v);
        next.push_back(q);
      }
    points = std::move(next);
  }
  std::vector<CollapseJob> jobs;
  for (const auto& p : points) {
    std::vector<std::string> overrides = o.overrides;
    for (const auto& [k, v] : p) overrides.push_back(k + "=" + v);
    CollapseJob job;
    job.scenario = resolve_collapse_scenario(o.scenario, o.preset, overrides);
    job.out = o.out / "points" / point_name(p);
    job.label = point_name(p);
    job.quiet = true;
    job.plot = !o.no_plot;
    job.checkpoint_every = o.checkpoint_every;
    jobs.push_back(std::move(job));
  }

  const int cores = Executor(common.threads).threads();
  const int concurrent = std::max(1, std::min<int>(o.jobs > 0 ? o.jobs : cores, static_cast<int>(jobs.size())));
  const int threads_each = std::max(1, cores / concurrent);
  if (!common.quiet)
    std::printf("regolith sweep: %zu points, %d at a time with %d thread%s each; output in %s\n", jobs.size(),
                concurrent, threads_each, threads_each == 1 ? "" : "s", o.out.string().c_str());

  std::vector<nlohmann::json> results(jobs.size());
  std::vector<std::string> errors(jobs.size());
  std::atomic<std::size_t> next{0};
  std::mutex print;
  auto worker = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < jobs.size();) {
      CollapseJob& job = jobs[k];
      job.threads = threads_each;
      std::string how = "ran";
      try {
        if (auto done = finished_result(job)) {
          results[k] = std::move(*done);
          how = "done before, skipped";
        } else {
          job.resume =
              std::filesystem::exists(job.out / "checkpoint.bin") && std::filesystem::exists(job.out / "scenario.toml");
          if (job.resume) how = "resumed";
          results[k] = run_collapse_job(job);
        }
      } catch (const std::exception& e) {
        errors[k] = e.what();
      }
      if (!common.quiet) {
        const std::lock_guard lock(print);
        if (errors[k].empty())
          std::printf("  [%zu/%zu] %s: slope %.1f deg (rule), %.1f deg (fit), e0 %.3f, %.0f s wall (%s)\n", k + 1,
                      jobs.size(), job.label.c_str(), results[k]["slope_angle_deg"].get<double>(),
                      results[k]["slope_angle_fit_deg"].get<double>(), results[k]["initial_void_ratio"].get<double>(),
                      results[k]["wall_s"].get<double>(), how.c_str());
        else
          std::printf("  [%zu/%zu] %s: FAILED: %s\n", k + 1, jobs.size(), job.label.c_str(), errors[k].c_str());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < concurrent; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  nlohmann::json table{{"varied", nlohmann::json::array()}, {"rows", nlohmann::json::array()}};
  for (const Axis& a : axes) table["varied"].push_back(a.key);
  const char* observables[] = {
      "slope_angle_deg", "slope_angle_fit_deg", "initial_void_ratio", "time_to_rest_s", "at_rest", "steps", "wall_s",
      "grains",          "spheres_total"};
  std::size_t failed = 0;
  write_file_atomically(o.out / "sweep.csv", [&](std::ostream& out) {
    for (const Axis& a : axes) out << a.key << ",";
    for (const char* ob : observables) out << ob << ",";
    out << "dir\n";
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      if (!errors[k].empty()) {
        ++failed;
        continue;
      }
      nlohmann::json row{{"dir", jobs[k].out.string()}};
      for (const auto& [key, v] : points[k]) {
        out << v << ",";
        row[key] = results[k]["parameters"].value(key, nlohmann::json(v));
      }
      for (const char* ob : observables) {
        out << results[k][ob].dump() << ",";
        row[ob] = results[k][ob];
      }
      out << jobs[k].out.string() << "\n";
      table["rows"].push_back(row);
    }
  });
  write_file_atomically(o.out / "sweep.json", [&](std::ostream& out) { out << table.dump(2) << "\n"; });
  if (!o.no_plot && failed < jobs.size()) run_plot_script("plot_sweep.py", o.out);
  if (!common.quiet)
    std::printf("wrote %s/sweep.csv, sweep.json%s\n", o.out.string().c_str(), o.no_plot ? "" : " and sweep_<key>.png");
  if (failed) {
    std::fprintf(stderr, "regolith: error: %zu of %zu sweep points failed (listed above)\n", failed, jobs.size());
    return 1;
  }
  return 0;
}

}  // namespace regolith
