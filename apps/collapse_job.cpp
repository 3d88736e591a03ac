#include "apps/collapse_job.hpp"

#include "apps/plots.hpp"
#include "engine/atomic_file.hpp"
#include "engine/collapse_run.hpp"
#include "engine/particle_csv.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace regolith {
namespace {

const char* phase_name(CollapsePhase p) {
  return p == CollapsePhase::settling ? "settling" : p == CollapsePhase::flowing ? "flowing" : "done";
}

// "integrate 87.7 s (24%)  rebuild 45.4 s (13%)  pairs 100.7 s (28%)  finish
// 128.8 s (36%)": where the wall time of these steps went.
std::string timing_text(const StepTimings& t) {
  const double total = t.total() > 0.0 ? t.total() : 1.0;
  char text[200];
  std::snprintf(text, sizeof text,
                "integrate %.4g s (%.0f%%)  rebuild %.4g s (%.0f%%)  pairs %.4g s (%.0f%%)  finish %.4g s (%.0f%%)",
                t.integrate, 100.0 * t.integrate / total, t.rebuild, 100.0 * t.rebuild / total, t.pairs,
                100.0 * t.pairs / total, t.finish, 100.0 * t.finish / total);
  return text;
}

// A progress line about once a second: simulated time, percent of the phase's
// expected length, steps/s, kinetic energy, time left in the phase; with
// `timing`, a second line with the step's parts since the last line.
class CollapseProgress {
 public:
  CollapseProgress(const CollapseScenario& s, const Simulation& sim, std::string label, bool quiet, bool timing)
      : s_(s), sim_(sim), dt_(sim.params().time_step), label_(std::move(label)), quiet_(quiet), timing_(timing) {}
  void operator()(const CollapseStatus& st) {
    if (quiet_) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::seconds(1)) return;
    const double wall = std::chrono::duration<double>(now - last_).count();
    const double rate = static_cast<double>(st.steps - last_steps_) / wall;
    last_ = now;
    last_steps_ = st.steps;
    // Settling ends by settle.max_time at the latest, the flow at rest.min_time at the earliest.
    const double phase_end = st.phase == CollapsePhase::settling ? s_.settle_max_time : s_.rest_min_time;
    const double phase_time = st.phase == CollapsePhase::settling ? st.time : st.since_gate;
    const double left = std::max(0.0, (phase_end - phase_time) / dt_ / std::max(rate, 1.0));
    std::fprintf(
        stderr, "  [%s] %-8s t = %.4f s (%3.0f%% of %.2f s)  %7.0f steps/s  KE = %.3e J (%.1e of m g d)  ETA %4.0f s\n",
        label_.c_str(), phase_name(st.phase), st.time, 100.0 * std::min(1.0, phase_time / phase_end), phase_end, rate,
        st.kinetic_energy, st.energy_ratio, left);
    if (timing_) {
      const StepTimings t = sim_.step_timings() - last_timings_;
      std::fprintf(stderr, "  [%s] timing %llu steps: %s  rebuilds %llu  candidate pairs %zu\n", label_.c_str(),
                   static_cast<unsigned long long>(t.steps), timing_text(t).c_str(),
                   static_cast<unsigned long long>(sim_.rebuilds() - last_rebuilds_), sim_.contacts().size());
      last_timings_ = sim_.step_timings();
      last_rebuilds_ = sim_.rebuilds();
    }
  }

 private:
  using Clock = std::chrono::steady_clock;
  const CollapseScenario& s_;
  const Simulation& sim_;
  double dt_;
  std::string label_;
  bool quiet_;
  bool timing_;
  StepTimings last_timings_;
  std::uint64_t last_rebuilds_ = sim_.rebuilds();
  Clock::time_point last_ = Clock::now();
  std::uint64_t last_steps_ = 0;
};

void write_profile_csv(const std::filesystem::path& file, const CollapseResult& r) {
  write_file_atomically(file, [&](std::ostream& out) {
    out << "x,surface,base,in_slope\n";
    char line[128];
    for (std::size_t k = 0; k < r.profile.surface.size(); ++k) {
      const double x = r.profile.x_centre(k);
      const bool in = x >= r.slope.x_top - 1e-12 && x <= r.slope.x_toe + 1e-12;
      std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g,%d\n", x, r.profile.surface[k], r.profile.base[k], in ? 1 : 0);
      out << line;
    }
  });
}

void write_json(const std::filesystem::path& file, const nlohmann::json& j) {
  write_file_atomically(file, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
}

}  // namespace

nlohmann::json parameters_json(const CollapseScenario& s) {
  nlohmann::json p = nlohmann::json::object();
  for (const auto& [key, value] : collapse_keys(s)) {
    if (!value.empty() && value.front() == '"')
      p[key] = value.substr(1, value.size() - 2);
    else
      p[key] = std::stod(value);
  }
  return p;
}

std::optional<nlohmann::json> finished_result(const CollapseJob& job) {
  const auto file = job.out / "RESULT.json";
  if (!std::filesystem::exists(file)) return std::nullopt;
  std::ifstream in(file);
  nlohmann::json result = nlohmann::json::parse(in, nullptr, false);
  if (result.is_discarded() || result.value("parameters", nlohmann::json()) != parameters_json(job.scenario))
    return std::nullopt;
  return result;
}

CollapseScenario scenario_of_run(const std::filesystem::path& dir) {
  const auto file = dir / "scenario.toml";
  if (!std::filesystem::exists(file))
    throw std::runtime_error(dir.string() + ": no scenario.toml: not a collapse run directory");
  return load_collapse_scenario(file, "", {});
}

nlohmann::json run_collapse_job(const CollapseJob& job) {
  const CollapseScenario& s = job.scenario;
  if (job.resume && !std::filesystem::exists(job.out / "checkpoint.bin"))
    throw std::runtime_error(job.out.string() + ": no checkpoint.bin to resume from");
  CollapseRun run(s, job.threads);
  const CollapseSpecimen& sp = run.specimen();
  const Simulation& sim = *sp.sim;
  if (job.resume) {
    run.resume_from(job.out / "checkpoint.bin");
  } else {
    // The resolved scenario first: it is what --resume and a later reader rebuild the run from.
    write_file_atomically(job.out / "scenario.toml", [&](std::ostream& o) {
      o << "# resolved collapse scenario (every key; regolith collapse " << job.out.string()
        << "/scenario.toml reruns it)\n"
        << run.scenario_text();
    });
  }
  if (!job.quiet) {
    std::printf("[%s] %zu grains of %d sphere%s (%zu elements), library %s\n", job.label.c_str(), sp.grains, s.elements,
                s.elements == 1 ? "" : "s", sim.elements().size(), sp.library_source.c_str());
    std::printf(
        "[%s] specimen %.3f x %.3f x %.3f mm (w x h x d), mean grain diameter %.1f um, floor %s, %d threads%s\n",
        job.label.c_str(), sp.width * 1e3, sp.height * 1e3, sp.depth * 1e3, sp.mean_diameter * 1e6,
        floor_kind_name(s.floor), Executor(job.threads).threads(), job.resume ? ", resumed" : "");
    std::printf("[%s] time step %.3g s (stability limit %.3g s), cn %.3g kg/s\n", job.label.c_str(),
                sim.params().time_step, sim.stability().time_step, sim.params().contact.cn);
  }
  CollapseOutputs outputs;
  outputs.dir = job.out;
  outputs.checkpoint_every = job.checkpoint_every;
  CollapseProgress progress(s, sim, job.label, job.quiet, job.timing);
  outputs.progress = [&](const CollapseStatus& st) { progress(st); };
  const CollapseResult r = run.run(outputs);

  write_profile_csv(job.out / "profile.csv", r);
  write_state_csv(job.out / "final_state.csv", sim);
  nlohmann::json j{
      {"slope_angle_deg", r.slope_angle_deg},
      {"slope_angle_fit_deg", r.slope_angle_fit_deg},
      {"initial_void_ratio", r.initial_void_ratio},
      {"initial_void_ratio_clumps", r.initial_void_ratio_clumps},
      {"time_to_rest_s", r.time_to_rest},
      {"at_rest", r.at_rest},
      {"settle_time_s", r.settle_time},
      {"settled_height_m", r.settled_height},
      {"steps", r.steps},
      {"wall_s", r.wall_seconds},
      {"grains", r.grains},
      {"spheres_total", r.spheres_total},
      {"fixed_grains", r.fixed_grains},
      {"escaped_grains", r.escaped_grains},
      {"floor_spheres", sp.floor_spheres},
      {"element_steps_per_s", r.wall_seconds > 0 ? double(r.spheres_total) * double(r.steps) / r.wall_seconds : 0.0},
      {"threads", Executor(job.threads).threads()},
      {"resumed", r.resumed},
      {"contact_list_rebuilds", r.rebuilds},
      {"step_time_s",
       {{"integrate", r.step_timings.integrate},
        {"rebuild", r.step_timings.rebuild},
        {"pairs", r.step_timings.pairs},
        {"finish", r.step_timings.finish},
        {"steps_timed", r.step_timings.steps}}},
      {"final_kinetic_energy_J", r.final_kinetic_energy},
      {"crest", {{"x_m", r.slope.x_top}, {"z_m", r.slope.z_top}}},
      {"toe", {{"x_m", r.slope.x_toe}, {"z_m", r.slope.z_toe}}},
      {"fit", {{"slope", r.slope.fit_slope}, {"intercept_m", r.slope.fit_intercept}, {"points", r.slope.fit_points}}},
      {"specimen",
       {{"width_m", sp.width},
        {"height_m", sp.height},
        {"depth_m", sp.depth},
        {"mean_grain_diameter_m", sp.mean_diameter},
        {"grain_scale", sp.grain_scale},
        {"library", sp.library_source},
        {"library_mean_surface_error", sp.library_mean_surface_error},
        {"effective_cn_kg_per_s", sim.params().contact.cn},
        {"effective_kn_N_per_m", sim.params().contact.kn},
        {"effective_kt_N_per_m", sim.params().contact.kt},
        {"time_step_s", sim.params().time_step},
        {"contact_model", sim.params().contact_model}}},
      {"parameters", parameters_json(s)},
  };
  write_json(job.out / "RESULT.json", j);
  if (job.plot) run_plot_script("plot_collapse.py", job.out);
  if (!job.quiet) {
    std::printf("[%s] slope angle %.1f deg (paper's rule), %.1f deg (line fit); initial void ratio %.3f\n",
                job.label.c_str(), r.slope_angle_deg, r.slope_angle_fit_deg, r.initial_void_ratio);
    std::printf("[%s] %s %.3f s after the gate opened (at t = %.3f s); %llu steps, %.1f s wall\n", job.label.c_str(),
                r.at_rest ? "at rest" : "NOT at rest: max_time reached", r.time_to_rest, r.settle_time,
                static_cast<unsigned long long>(r.steps), r.wall_seconds);
    std::printf("[%s] step time: %s\n", job.label.c_str(), timing_text(r.step_timings).c_str());
  }
  if (!r.at_rest)
    std::fprintf(stderr, "regolith: warning: [%s] the heap was still moving at max_time (%.3g s after the gate)\n",
                 job.label.c_str(), s.max_time);
  return j;
}

}  // namespace regolith
