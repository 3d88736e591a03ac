// `regolith demo`: a small settle-and-collapse of spheres and clumps built in,
// so a new user sees the engine work without any input file. A column of grains
// settles between a back wall and a gate on a floor, periodic front to back;
// the grains touching the floor are fixed (as in the paper), the gate is
// removed and the column collapses into a heap.
#include "apps/commands.hpp"
#include "apps/progress.hpp"
#include "engine/lattice_fill.hpp"
#include "engine/particle_csv.hpp"
#include "engine/random.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace regolith {
namespace {

constexpr double kWidth = 0.6e-3;    // column width (gate position), m
constexpr double kDepth = 0.4e-3;    // periodic depth, m
constexpr double kDensity = 2700.0;  // kg/m^3

std::vector<ClumpTemplate> demo_templates(Random& rng, int spheres, int clumps) {
  std::vector<ClumpTemplate> t;
  for (int k = 0; k < spheres; ++k)  // diameters uniform in 0.06-0.10 mm
    t.push_back(ClumpTemplate::sphere(0.5 * rng.uniform(0.06e-3, 0.10e-3), kDensity));
  for (int k = 0; k < clumps; ++k) {
    const double r = 0.5 * rng.uniform(0.05e-3, 0.07e-3);
    std::vector<Vec3> c{Vec3(-0.6 * r, 0, 0), Vec3(0.6 * r, 0, 0)};
    std::vector<double> radii{r, 0.8 * r};
    if (k % 2 == 1) {  // every other clump: a bent three-sphere grain
      c.push_back(Vec3(0.1 * r, 0.9 * r, 0.2 * r));
      radii.push_back(0.7 * r);
    }
    t.push_back(ClumpTemplate::from_spheres(c, radii, kDensity));
  }
  return t;
}

struct Heap {
  double height_at_wall = 0.0;  // m
  double toe = 0.0;             // m, furthest element surface from the back wall
};

Heap measure_heap(const Simulation& sim) {
  Heap h;
  const ElementStore& e = sim.elements();
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double top = e.position[k].z() + e.radius[k];
    if (e.position[k].x() < 0.1e-3) h.height_at_wall = std::max(h.height_at_wall, top);
    if (e.position[k].z() < 0.5e-3) h.toe = std::max(h.toe, e.position[k].x() + e.radius[k]);
  }
  return h;
}

void run_until(Simulation& sim, double end, Progress& progress) {
  const auto steps = static_cast<std::uint64_t>(std::llround(end / sim.params().time_step));
  progress.restart(sim.time(), sim.steps_done());
  while (sim.steps_done() < steps) {
    sim.step(std::min<std::uint64_t>(500, steps - sim.steps_done()));
    progress.update(sim.time(), sim.steps_done(), sim.kinetic_energy());
  }
}

}  // namespace

int demo_command(const DemoOptions& demo, const CommonOptions& common) {
  SimulationParams params;  // Table 3 of the paper in SI
  params.threads = common.threads;
  Simulation sim(params);
  Random rng(demo.seed);
  const std::vector<ClumpTemplate> shapes = demo_templates(rng, demo.spheres, demo.clumps);
  std::vector<double> bounding;
  for (const auto& s : shapes) {
    sim.add_template(s);
    bounding.push_back(s.bounding_radius());
  }
  // Shuffle which shape sits where, so spheres and clumps mix in the column.
  std::vector<TemplateId> order(shapes.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<TemplateId>(k);
  for (std::size_t k = order.size(); k > 1; --k)
    std::swap(order[k - 1], order[static_cast<std::size_t>(rng.uniform() * static_cast<double>(k))]);
  std::vector<double> ordered_bounding;
  for (TemplateId t : order) ordered_bounding.push_back(bounding[t]);
  const auto placed = fill_lattice(LatticeFill{Vec3(0, 0, 0), Vec3(kWidth, kDepth, 0), demo.seed}, ordered_bounding);
  for (std::size_t k = 0; k < placed.size(); ++k) sim.add_clump(order[k], placed[k]);

  Wall floor{"floor", Vec3::Zero(), Vec3::UnitZ()};
  Wall back{"back wall", Vec3::Zero(), Vec3::UnitX()};
  Wall gate{"gate", Vec3(kWidth, 0, 0), -Vec3::UnitX()};
  gate.lo = Vec3(kWidth, -1.0, 0.0);  // a plate: the gate spans the column height only
  gate.hi = Vec3(kWidth, 1.0, 1.0);
  gate.remove_at = demo.settle_time;
  sim.add_wall(floor);
  sim.add_wall(back);
  sim.add_wall(gate);
  sim.set_periodic(1, 0.0, kDepth);
  sim.initialize();

  std::printf("regolith demo: settle a column of grains, remove the gate, let it collapse\n");
  std::printf("  %zu grains (%d spheres, %d clumps of 2-3 spheres), %zu elements, %d threads\n", sim.clumps().size(),
              demo.spheres, demo.clumps, sim.elements().size(), Executor(common.threads).threads());
  std::printf("  column %.2f mm wide, %.2f mm deep (periodic), contact law of the paper's Table 3\n", kWidth * 1e3,
              kDepth * 1e3);
  std::printf("  time step %.3g s; stability limit %.3g s (%s)\n", params.time_step, sim.stability().time_step,
              sim.stability().reason.c_str());

  const auto t0 = std::chrono::steady_clock::now();
  Progress progress(demo.end_time, common.quiet);
  std::printf("  settling until t = %.3f s ...\n", demo.settle_time);
  run_until(sim, demo.settle_time - params.time_step, progress);
  const Heap column = measure_heap(sim);

  // Fix the grains resting on the floor, as the paper does before opening the gate.
  std::size_t fixed = 0;
  for (ClumpId c = 0; c < sim.clumps().size(); ++c) {
    const ElementId first = sim.clumps().first_element[c];
    bool on_floor = false;
    for (ElementId e = first; e < first + sim.clumps().element_count[c]; ++e)
      on_floor = on_floor || sim.elements().position[e].z() < 1.05 * sim.elements().radius[e];
    if (on_floor) {
      sim.set_fixed(c, true);
      ++fixed;
    }
  }
  std::printf("  settled: column %.3f mm high, kinetic energy %.3g J; fixed %zu grains on the floor\n",
              column.height_at_wall * 1e3, sim.kinetic_energy(), fixed);
  std::printf("  gate removed at t = %.3f s, flowing until t = %.3f s ...\n", demo.settle_time, demo.end_time);
  run_until(sim, demo.end_time, progress);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const Heap heap = measure_heap(sim);
  const double angle = std::atan2(heap.height_at_wall, heap.toe) * 180.0 / std::numbers::pi;
  std::printf("  heap: %.3f mm high at the back wall, toe at %.3f mm: mean slope %.1f deg (height/width, crude)\n",
              heap.height_at_wall * 1e3, heap.toe * 1e3, angle);
  std::printf("  final kinetic energy %.3g J, %zu touching pairs\n", sim.kinetic_energy(), sim.touching_pairs());
  std::printf("  %llu steps, %llu contact-list rebuilds, %.1f s wall, %.3g element-steps/s\n",
              static_cast<unsigned long long>(sim.steps_done()), static_cast<unsigned long long>(sim.rebuilds()), wall,
              static_cast<double>(sim.elements().size() * sim.steps_done()) / wall);
  const auto out = demo.out / "final_state.csv";
  write_state_csv(out, sim);
  std::printf("  wrote %s (one row per sphere: id,x,y,z,radius,vx,vy,vz,wx,wy,wz)\n", out.string().c_str());
  return 0;
}

}  // namespace regolith
