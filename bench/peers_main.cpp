// regolith's side of bench/compare-peers.sh: the peer cases of issue 7 (see
// bench/columns.hpp), timed the way the LIGGGHTS side is (the stepping loop
// only, not the set-up), with one JSON line per command on stdout.
//
//   regolith_peers specimen --kind spheres --elements 30000 [--liggghts FILE] [--lammps FILE [--rigid FILE]]
//                           [--multisphere DIR]
//   regolith_peers run --kind spheres --elements 30000 --phase settled --steps 10000 --threads 1
//   (specimen and run also take --skin METRES; 0, the default, is the engine's own skin)
//   regolith_peers restitution [--speed 0.01]
#include "bench/columns.hpp"
#include "bench/liggghts_multisphere.hpp"
#include "engine/integrator.hpp"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace regolith::bench {
namespace {

using Options = std::map<std::string, std::string>;

Options parse(int argc, char** argv) {
  Options o;
  for (int k = 2; k < argc; ++k) {
    const std::string key = argv[k];
    if (key.rfind("--", 0) != 0 || k + 1 >= argc) throw std::invalid_argument("expected --key value, got " + key);
    o[key.substr(2)] = argv[++k];
  }
  return o;
}

std::string get(const Options& o, const std::string& key, const std::string& fallback) {
  const auto it = o.find(key);
  return it == o.end() ? fallback : it->second;
}

ColumnSpec spec_of(const Options& o) {
  ColumnSpec s;
  s.kind = parse_kind(get(o, "kind", "spheres"));
  s.elements = std::stoul(get(o, "elements", "30000"));
  s.phase = parse_phase(get(o, "phase", "settled"));
  s.threads = std::stoi(get(o, "threads", "1"));
  s.skin = std::stod(get(o, "skin", "0"));
  if (!(s.skin >= 0.0)) throw std::invalid_argument("--skin must be >= 0 m (0: the engine's default)");
  return s;
}

// FNV-1a over the bits of the clumps' dynamic state and the element forces: equal
// hashes for 1 and 2 threads (or two versions of the engine) mean bitwise equal runs.
// A centred sphere's orientation is left out: the engine keeps the one it was
// given (centred_sphere), which for a cached specimen depends on the engine that
// settled it.
std::uint64_t state_hash(const Simulation& sim) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const auto& v) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(v.data());
    for (std::size_t k = 0; k < v.size() * sizeof(v[0]); ++k) h = (h ^ bytes[k]) * 1099511628211ull;
  };
  mix(sim.clumps().position);
  mix(sim.clumps().velocity);
  mix(sim.clumps().angular_velocity);
  std::vector<Quat> turned;
  for (std::size_t c = 0; c < sim.clumps().size(); ++c)
    if (!centred_sphere(sim.clumps(), c, sim.elements())) turned.push_back(sim.clumps().orientation[c]);
  mix(turned);
  mix(sim.elements().force);
  mix(sim.elements().torque);
  return h;
}

double contacts_per_element(const Simulation& sim) {
  return 2.0 * static_cast<double>(sim.touching_pairs()) / static_cast<double>(sim.elements().size());
}

int specimen(const Options& o) {
  ColumnSpec s = spec_of(o);
  s.threads = 0;
  const Column col = make_column(s);
  const std::string data = get(o, "liggghts", "");
  if (!data.empty()) write_liggghts_data(col, data);
  const std::string lammps = get(o, "lammps", "");
  if (!lammps.empty()) write_lammps_data(col, lammps, get(o, "rigid", lammps + ".rigid"));
  const std::string multisphere = get(o, "multisphere", "");
  if (!multisphere.empty()) write_liggghts_multisphere(col, multisphere);
  double zmax = 0.0;
  for (const Vec3& x : col.sim->elements().position) zmax = std::max(zmax, x.z());
  // The largest clump's extent, which LAMMPS's rigid bodies need in the ghost cutoff.
  double bounding = 0.0;
  for (const ClumpTemplate& t : col.sim->templates()) bounding = std::max(bounding, t.bounding_radius());
  std::printf(
      "{\"kind\": \"%s\", \"elements\": %zu, \"clumps\": %zu, \"width\": %.17g, \"depth\": %.17g, \"height\": %.6g, "
      "\"contacts_per_element\": %.4f, \"skin\": %.6g, \"bounding_radius\": %.6g}\n",
      get(o, "kind", "spheres").c_str(), col.sim->elements().size(), col.sim->clumps().size(), col.width, col.depth,
      zmax, contacts_per_element(*col.sim), col.sim->skin(), bounding);
  return 0;
}

int run(const Options& o) {
  const ColumnSpec s = spec_of(o);
  const std::size_t steps = std::stoul(get(o, "steps", "10000"));
  const Column col = make_column(s);
  Simulation& sim = *col.sim;
  const std::uint64_t rebuilds0 = sim.rebuilds();
  const StepTimings timings0 = sim.step_timings();
  const auto t0 = std::chrono::steady_clock::now();
  sim.step(steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Where the run's time went, by part of the step (engine/step_timings.hpp).
  const StepTimings parts = sim.step_timings() - timings0;
  const double element_steps = static_cast<double>(sim.elements().size()) * static_cast<double>(steps);
  const MemoryUse memory = sim.memory_use();
  std::printf(
      "{\"engine\": \"regolith\", \"kind\": \"%s\", \"phase\": \"%s\", \"elements\": %zu, \"threads\": %d, "
      "\"steps\": %zu, \"wall_s\": %.6g, \"element_steps_per_s\": %.6g, \"contacts_per_element\": %.4f, "
      "\"candidate_pairs\": %zu, \"skin\": %.6g, \"rebuilds\": %llu, \"kinetic_energy\": %.6g, \"state_hash\": "
      "\"%016llx\", "
      "\"memory_bytes\": {\"elements\": %zu, \"clumps\": %zu, \"walls\": %zu, \"contacts\": %zu, "
      "\"spare_contacts\": %zu, \"grid\": %zu, \"total\": %zu}, \"step_time_s\": {\"integrate\": %.6g, "
      "\"rebuild\": %.6g, \"pairs\": %.6g, \"finish\": %.6g}}\n",
      get(o, "kind", "spheres").c_str(), get(o, "phase", "settled").c_str(), sim.elements().size(), s.threads, steps,
      wall, element_steps / wall, contacts_per_element(sim), sim.contacts().size(), sim.skin(),
      static_cast<unsigned long long>(sim.rebuilds() - rebuilds0), sim.kinetic_energy(),
      static_cast<unsigned long long>(state_hash(sim)), memory.elements, memory.clumps, memory.walls, memory.contacts,
      memory.spare_contacts, memory.grid, memory.total(), parts.integrate, parts.rebuild, parts.pairs, parts.finish);
  return 0;
}

// Two equal spheres (d = 0.08 mm, 2700 kg/m^3) meet head-on at +-speed, no
// gravity; e = -(relative velocity after) / (before). The linear dashpot's
// analytical value is exp(-pi zeta / sqrt(1 - zeta^2)), zeta = cn / (2 sqrt(kn m*)).
int restitution(const Options& o) {
  const double speed = std::stod(get(o, "speed", "0.01"));
  const double r = 0.04e-3;
  SimulationParams p;
  p.gravity = Vec3::Zero();
  p.threads = 1;
  Simulation sim(p);
  sim.set_warning_handler([](const std::string&) {});
  const TemplateId t = sim.add_template(ClumpTemplate::sphere(r, 2700.0));
  const double gap = 0.01 * r;
  sim.add_clump(t, ClumpInit{Vec3(-r - gap / 2, 0, 0), Quat::Identity(), Vec3(speed, 0, 0)});
  sim.add_clump(t, ClumpInit{Vec3(r + gap / 2, 0, 0), Quat::Identity(), Vec3(-speed, 0, 0)});
  sim.initialize();
  const std::size_t steps = static_cast<std::size_t>(std::stoul(get(o, "steps", "200")));
  sim.step(steps);
  const double after = sim.clumps().velocity[1].x() - sim.clumps().velocity[0].x();
  const double m = sim.clumps().mass[0];
  const double meff = 0.5 * m;
  const double zeta = p.contact.cn / (2.0 * std::sqrt(p.contact.kn * meff));
  const double analytical = std::exp(-3.141592653589793 * zeta / std::sqrt(1.0 - zeta * zeta));
  std::printf("{\"engine\": \"regolith\", \"restitution\": %.6f, \"analytical\": %.6f, \"mass\": %.9g}\n",
              after / (2.0 * speed), analytical, m);
  return 0;
}

}  // namespace
}  // namespace regolith::bench

int main(int argc, char** argv) {
  using namespace regolith::bench;
  try {
    const std::string cmd = argc > 1 ? argv[1] : "";
    const Options o = parse(argc, argv);
    if (cmd == "specimen") return specimen(o);
    if (cmd == "run") return run(o);
    if (cmd == "restitution") return restitution(o);
    std::fprintf(stderr, "usage: regolith_peers specimen|run|restitution [--key value ...]\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "regolith_peers: %s\n", e.what());
    return 1;
  }
}
