// `regolith clump`: every grain of a GRAINS.h5 to a rigid clump of K spheres;
// writes LIBRARY.h5 and optionally CLUMPS.csv, a JSON report and plots.
#include "apps/clump_command.hpp"

#include "apps/plots.hpp"
#include "engine/atomic_file.hpp"
#include "preprocessing/grain_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace regolith {
namespace {

struct EsStats {
  double mean = 0, median = 0, sd = 0, max = 0, volume_ratio_mean = 0, iterations_mean = 0;
  std::size_t unconverged = 0;
};

EsStats stats(const prep::GrainLibrary& lib) {
  EsStats s;
  const std::size_t n = lib.grains.size();
  if (n == 0) return s;
  std::vector<double> es;
  for (const auto& g : lib.grains) {
    es.push_back(g.surface_error);
    s.mean += g.surface_error / double(n);
    s.volume_ratio_mean += g.volume_ratio / double(n);
    s.iterations_mean += double(g.iterations) / double(n);
    s.unconverged += g.converged ? 0 : 1;
  }
  std::sort(es.begin(), es.end());
  s.median = n % 2 ? es[n / 2] : 0.5 * (es[n / 2 - 1] + es[n / 2]);
  s.max = es.back();
  for (double e : es) s.sd += (e - s.mean) * (e - s.mean);
  s.sd = n > 1 ? std::sqrt(s.sd / double(n - 1)) : 0.0;
  return s;
}

nlohmann::json stats_json(const EsStats& s) {
  return {{"mean", s.mean}, {"median", s.median}, {"sd", s.sd}, {"max", s.max}};
}

}  // namespace

int clump_command(const ClumpCommandOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const prep::GrainFile file = prep::read_grain_file(o.grains);
  const Executor exec(o.threads);
  const auto& s = o.settings;
  if (!o.quiet)
    std::printf("regolith clump: %s, %zu grains, %d spheres each by %s, %d threads\n", o.grains.string().c_str(),
                file.grains.size(), s.fit.spheres, s.method.c_str(), exec.threads());
  prep::LibraryBuild build = prep::build_grain_library(file.labels, file.grains, s, exec);
  build.library.source = o.grains.string();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  prep::write_grain_library(o.out, build.library);
  if (!o.csv.empty()) prep::write_clumps_csv(o.csv, build.library);

  const EsStats st = stats(build.library);
  nlohmann::json j;
  j["grains_file"] = o.grains.string();
  j["K"] = s.fit.spheres;
  j["method"] = s.method;
  j["max_protrusion_voxels"] = s.fit.max_protrusion;
  j["density_kg_m3"] = s.density;
  j["voxel_size_m"] = file.labels.voxel_size;
  j["grains_fitted"] = build.library.grains.size();
  j["grains_skipped"] = build.skipped.size();
  nlohmann::json skipped = nlohmann::json::array();
  for (const auto& k : build.skipped) skipped.push_back({{"label", k.label}, {"reason", k.reason}});
  j["skipped"] = skipped;
  j["Es"] = stats_json(st);
  j["volume_ratio_mean"] = st.volume_ratio_mean;
  j["iterations_mean"] = st.iterations_mean;
  j["unconverged"] = st.unconverged;
  j["threads"] = exec.threads();
  j["wall_s"] = wall;

  if (!o.plots.empty()) {
    // Fig. 17: mean Es against K for every method, on the same grains.
    const std::vector<int> ks{1, 2, 3, 5, 10, 20};
    nlohmann::json sweep = {{"K", ks}};
    for (const auto& m : prep::clump_methods) {
      std::vector<double> mean;
      for (int k : ks) {
        prep::LibraryBuildSettings sk = s;
        sk.method = std::string(m.name);
        sk.fit.spheres = k;
        mean.push_back(stats(prep::build_grain_library(file.labels, file.grains, sk, exec).library).mean);
        if (!o.quiet) std::printf("  %s K = %d: mean Es %.4f\n", sk.method.c_str(), k, mean.back());
      }
      sweep[std::string(m.name)] = mean;
    }
    j["mean_Es_against_K"] = sweep;
    nlohmann::json plot = {{"K", s.fit.spheres}, {"method", s.method}, {"sweep", sweep}};
    std::vector<double> es;
    for (const auto& g : build.library.grains) es.push_back(g.surface_error);
    plot["Es"] = es;
    std::filesystem::create_directories(o.plots);
    write_file_atomically(o.plots / "clump-plot-data.json", [&](std::ostream& out) { out << plot.dump() << "\n"; });
    run_plot_script("plot_clumps.py", o.plots);
  }
  if (!o.json.empty()) write_file_atomically(o.json, [&](std::ostream& out) { out << j.dump(2) << "\n"; });

  if (!o.quiet) {
    std::printf("  fitted %zu grains, skipped %zu", build.library.grains.size(), build.skipped.size());
    std::size_t shown = 0;
    for (const auto& k : build.skipped)
      if (k.reason != "cut by the field of view" && shown++ < 5)
        std::printf("; grain %u: %s", k.label, k.reason.c_str());
    std::printf("\n  Es mean %.4f, median %.4f, sd %.4f, max %.4f; clump/grain volume %.3f; %zu not converged\n",
                st.mean, st.median, st.sd, st.max, st.volume_ratio_mean, st.unconverged);
    std::printf("  wrote %s in %.2f s\n", o.out.string().c_str(), wall);
  }
  return 0;
}

}  // namespace regolith
