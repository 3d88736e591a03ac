#include "engine/collapse_run.hpp"

#include "engine/checkpoint.hpp"
#include "engine/scenario_keys.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace regolith {
namespace {

constexpr double kCheckInterval = 0.5e-3;  // s of simulated time between criteria checks

std::vector<std::uint8_t> element_fixed_flags(const Simulation& sim) {
  std::vector<std::uint8_t> fixed(sim.elements().size());
  for (std::size_t e = 0; e < fixed.size(); ++e) fixed[e] = sim.clumps().fixed[sim.elements().owner[e]];
  return fixed;
}

HeapProfile profile_of(const Simulation& sim, double bin) {
  const auto fixed = element_fixed_flags(sim);
  return surface_profile(sim.elements().position, sim.elements().radius, fixed, bin);
}

// The criteria look at translation only: a grain spinning in place about the
// vertical (nothing in the contact law resists twisting) changes nothing in the
// heap, yet would keep the total kinetic energy up for ever.
double translational_energy(const Simulation& sim) {
  double sum = 0.0;
  for (ClumpId c = 0; c < sim.clumps().size(); ++c) sum += sim.translational_kinetic_energy(c);
  return sum;
}

std::string snapshot_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "snapshots/snap_%06zu", index);
  return name;
}

}  // namespace

CollapseRun::CollapseRun(CollapseScenario scenario, int threads)
    : scenario_(std::move(scenario)), specimen_(build_collapse_specimen(scenario_, threads)) {
  const Simulation& sim = *specimen_.sim;
  double top = 0.0;
  for (std::size_t e = 0; e < sim.elements().size(); ++e)
    top = std::max(top, sim.elements().position[e].z() + sim.elements().radius[e]);
  // The settle criterion only counts once the highest grain could have landed.
  book_.fall_time = std::sqrt(2.0 * top / std::max(scenario_.gravity, 1e-3));
}

std::string CollapseRun::scenario_text() const {
  std::ostringstream s;
  for (const auto& [k, v] : collapse_keys(scenario_)) s << k << " = " << v << "\n";
  return s.str();
}

std::map<std::string, double> CollapseRun::book_numbers() const {
  return {{"phase", static_cast<double>(book_.phase)},
          {"gate_time", book_.gate_time},
          {"fall_time", book_.fall_time},
          {"next_snapshot", book_.next_snapshot},
          {"wall_before", book_.wall_before},
          {"time_to_rest", book_.time_to_rest},
          {"at_rest", book_.at_rest ? 1.0 : 0.0},
          {"fixed_grains", static_cast<double>(book_.fixed_grains)},
          {"escaped_grains", static_cast<double>(book_.escaped_grains)},
          {"void_ratio", book_.void_ratio},
          {"void_ratio_clumps", book_.void_ratio_clumps},
          {"settled_height", book_.settled_height}};
}

void CollapseRun::resume_from(const std::filesystem::path& file) {
  Checkpoint c = read_checkpoint(file);
  const std::string expected = scenario_text();
  const auto split = c.text.find("# snapshots\n");
  const std::string stored = c.text.substr(0, split);
  if (stored != expected)
    throw std::runtime_error(file.string() + ": the checkpoint is of another scenario; resume with the same keys");
  if (split != std::string::npos) {
    std::istringstream lines(c.text.substr(split + 12));
    SnapshotEntry e;
    while (lines >> e.file >> e.time >> e.elements) snapshots_.push_back(e);
  }
  auto number = [&](const char* key) {
    const auto it = c.numbers.find(key);
    if (it == c.numbers.end()) throw std::runtime_error(file.string() + ": checkpoint lacks '" + key + "'");
    return it->second;
  };
  book_.phase = static_cast<CollapsePhase>(static_cast<int>(number("phase")));
  book_.gate_time = number("gate_time");
  book_.fall_time = number("fall_time");
  book_.next_snapshot = number("next_snapshot");
  book_.wall_before = number("wall_before");
  book_.time_to_rest = number("time_to_rest");
  book_.at_rest = number("at_rest") != 0.0;
  book_.fixed_grains = static_cast<std::size_t>(number("fixed_grains"));
  book_.escaped_grains = static_cast<std::size_t>(number("escaped_grains"));
  book_.void_ratio = number("void_ratio");
  book_.void_ratio_clumps = number("void_ratio_clumps");
  book_.settled_height = number("settled_height");
  specimen_.sim->restore_dynamic_state(std::move(c.state));
  resumed_ = true;
}

void CollapseRun::open_gate() {
  Simulation& sim = *specimen_.sim;
  const double bin = scenario_.profile_bin > 0.0 ? scenario_.profile_bin : specimen_.mean_diameter;
  const double floor_top = specimen_.floor_spheres ? specimen_.mean_diameter : 0.0;
  book_.settled_height = mean_surface_height(profile_of(sim, bin), specimen_.width) - floor_top;
  const double bulk = specimen_.width * specimen_.depth * book_.settled_height;
  book_.void_ratio = bulk / specimen_.solid_volume - 1.0;
  book_.void_ratio_clumps = bulk / specimen_.clump_volume - 1.0;
  if (scenario_.floor == FloorKind::column) {
    const ClumpStore& c = sim.clumps();
    const ElementStore& e = sim.elements();
    for (ClumpId k = 0; k < specimen_.grains; ++k) {
      bool on_floor = false;
      for (ElementId j = c.first_element[k]; j < c.first_element[k] + c.element_count[k]; ++j)
        on_floor = on_floor || e.position[j].z() < 1.05 * e.radius[j];
      if (on_floor) {
        sim.set_fixed(k, true);
        ++book_.fixed_grains;
      }
    }
  }
  sim.remove_wall_at(specimen_.gate_wall, sim.time());
  book_.gate_time = sim.time();
  book_.phase = CollapsePhase::flowing;
}

void CollapseRun::freeze_escaped() {
  Simulation& sim = *specimen_.sim;
  for (ClumpId k = 0; k < specimen_.grains; ++k)
    if (!sim.clumps().fixed[k] && sim.clumps().position[k].x() > specimen_.floor_length) {
      sim.set_fixed(k, true);
      ++book_.escaped_grains;
    }
}

CollapseResult CollapseRun::run(const CollapseOutputs& out) {
  Simulation& sim = *specimen_.sim;
  const CollapseScenario& s = scenario_;
  const auto start = std::chrono::steady_clock::now();
  auto wall = [&] {
    return book_.wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const double dt = sim.params().time_step;
  const auto chunk = static_cast<std::size_t>(std::max(1.0, std::round(kCheckInterval / dt)));
  const std::filesystem::path checkpoint_file =
      out.checkpoint_file.empty() ? out.dir / "checkpoint.bin" : out.checkpoint_file;
  const bool snapshots = !out.dir.empty();
  auto snapshot = [&] {
    if (!snapshots) return;
    snapshots_.push_back(write_snapshot(out.dir, snapshot_name(snapshots_.size()), sim));
    write_snapshot_series(out.dir / "snapshots.xdmf", snapshots_);
  };
  if (snapshots && snapshots_.empty()) snapshot();  // the placed specimen

  while (book_.phase != CollapsePhase::done) {
    sim.step(chunk);
    const double t = sim.time();
    double ke = translational_energy(sim);
    double ratio = ke / specimen_.energy_scale;
    if (book_.phase == CollapsePhase::settling) {
      if ((t >= book_.fall_time && ratio < s.settle_kinetic_energy) || t >= s.settle_max_time) open_gate();
    } else {
      const std::size_t before = book_.escaped_grains;
      freeze_escaped();
      if (book_.escaped_grains != before) {
        ke = translational_energy(sim);
        ratio = ke / specimen_.energy_scale;
      }
      const double since = t - book_.gate_time;
      if (since >= s.rest_min_time && ratio < s.rest_kinetic_energy) {
        book_.at_rest = true;
        book_.time_to_rest = since;
        book_.phase = CollapsePhase::done;
      } else if (since >= s.max_time) {
        book_.time_to_rest = since;
        book_.phase = CollapsePhase::done;
      }
    }
    if (s.snapshot_every > 0.0 && t >= (book_.next_snapshot + 1.0) * s.snapshot_every) {
      book_.next_snapshot = std::floor(t / s.snapshot_every);
      snapshot();
    }
    if (out.checkpoint_every > 0.0 && book_.phase != CollapsePhase::done &&
        std::floor(t / out.checkpoint_every) >
            std::floor((t - static_cast<double>(chunk) * dt) / out.checkpoint_every)) {
      Checkpoint c{scenario_text() + "# snapshots\n", book_numbers(), sim.dynamic_state()};
      c.numbers["wall_before"] = wall();  // what a resumed run starts its wall clock from
      for (const SnapshotEntry& e : snapshots_)
        c.text += e.file + " " + format_number(e.time) + " " + std::to_string(e.elements) + "\n";
      write_checkpoint(checkpoint_file, c);
    }
    if (out.progress)
      out.progress({book_.phase, t, book_.phase == CollapsePhase::settling ? 0.0 : t - book_.gate_time,
                    sim.steps_done(), ke, ratio});
  }
  snapshot();

  CollapseResult r;
  const double bin = s.profile_bin > 0.0 ? s.profile_bin : specimen_.mean_diameter;
  r.profile = profile_of(sim, bin);
  r.slope = measure_slope(r.profile, specimen_.mean_diameter);
  r.slope_angle_deg = r.slope.angle_rule_deg;
  r.slope_angle_fit_deg = r.slope.angle_fit_deg;
  r.initial_void_ratio = book_.void_ratio;
  r.initial_void_ratio_clumps = book_.void_ratio_clumps;
  r.settled_height = book_.settled_height;
  r.settle_time = book_.gate_time;
  r.time_to_rest = book_.time_to_rest;
  r.at_rest = book_.at_rest;
  r.steps = sim.steps_done();
  r.wall_seconds = wall();
  r.fixed_grains = book_.fixed_grains;
  r.escaped_grains = book_.escaped_grains;
  r.grains = specimen_.grains;
  r.spheres_total = sim.elements().size();
  r.rebuilds = sim.rebuilds();
  r.step_timings = sim.step_timings();
  r.final_kinetic_energy = sim.kinetic_energy();
  r.snapshots = snapshots_;
  r.resumed = resumed_;
  return r;
}

}  // namespace regolith
