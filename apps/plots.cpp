#include "apps/plots.hpp"

#include "engine/atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <stdexcept>

namespace regolith {
namespace {

std::filesystem::path script_dir() {
  if (const char* env = std::getenv("REGOLITH_SCRIPT_DIR")) return env;
  if (std::filesystem::exists(REGOLITH_INSTALLED_SCRIPT_DIR)) return REGOLITH_INSTALLED_SCRIPT_DIR;
  return REGOLITH_SOURCE_SCRIPT_DIR;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

void run_plot_script(const std::string& script, const std::filesystem::path& dir) {
  const auto path = script_dir() / script;
  if (!std::filesystem::exists(path))
    throw std::runtime_error("plots: " + path.string() + " not found (set REGOLITH_SCRIPT_DIR)");
  // Debian's interpreter, which has Debian's matplotlib, unless told otherwise.
  const char* env = std::getenv("REGOLITH_PYTHON");
  const std::string python = env ? env : std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = quoted(python) + " " + quoted(path.string()) + " " + quoted(dir.string());
  const int status = std::system(cmd.c_str());
  if (status != 0)
    throw std::runtime_error("plots: '" + cmd + "' failed (python3 with matplotlib is needed: scripts/setup.sh)");
}

void write_segmentation_plots(const std::filesystem::path& dir, const prep::SegmentResult& r) {
  nlohmann::json j;
  const auto& h = r.histogram;
  j["histogram"] = {
      {"min_level", h.min_level},
      {"counts", std::vector<std::uint64_t>(h.counts.begin() + h.min_level, h.counts.begin() + h.max_level + 1)}};
  j["threshold"] = {{"valley", r.threshold.valley.threshold}, {"otsu", r.threshold.otsu}, {"used", r.threshold.used}};
  j["curve"] = {{"diameter_m", r.population.curve.diameter},
                {"passing_mass", r.population.curve.passing_mass},
                {"passing_number", r.population.curve.passing_number}};
  j["d50_m"] = r.population.d50;
  std::vector<double> ba, cb;
  for (std::size_t k = 0; k < r.grains.size(); ++k)
    if (r.in_stats[k]) ba.push_back(r.grains[k].b_over_a), cb.push_back(r.grains[k].c_over_b);
  j["b_over_a"] = ba;
  j["c_over_b"] = cb;
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "segmentation-plot-data.json", [&](std::ostream& out) { out << j.dump() << "\n"; });
  run_plot_script("plot_segmentation.py", dir);
}

}  // namespace regolith
