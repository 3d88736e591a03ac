// Google Benchmark suite of the engine on settled beds: the contact force
// kernel alone (pairs/s), the neighbour-list build, the reductions, the
// integration, and a whole step (element-steps/s), for 3k/30k/300k spheres and
// ten-sphere clumps: the periodic beds of bench/beds.hpp and the peer cases B1
// and B2 of bench/columns.hpp (walls, gate, periodic y), settled and flowing.
// Run by bench/run.sh, which keeps the JSON output.
#include "bench/beds.hpp"
#include "bench/columns.hpp"
#include "engine/integrator.hpp"
#include "kernels/contact_models.hpp"
#include "kernels/reduction.hpp"

#include <benchmark/benchmark.h>

#include <map>

namespace regolith::bench {
namespace {

// Beds are expensive to build; keep one per (kind, tiles, threads).
Simulation& bed(BedKind kind, std::size_t tiles, int threads) {
  static std::map<std::tuple<int, std::size_t, int>, std::unique_ptr<Simulation>> beds;
  auto& slot = beds[{static_cast<int>(kind), tiles, threads}];
  if (!slot) slot = make_bed(BedSpec{kind, tiles, threads});
  return *slot;
}

void counters(benchmark::State& state, const Simulation& sim) {
  state.counters["elements"] = static_cast<double>(sim.elements().size());
  state.counters["pairs"] = static_cast<double>(sim.contacts().size());
  state.counters["touching"] = static_cast<double>(sim.touching_pairs());
  state.counters["touching_per_element"] =
      2.0 * static_cast<double>(sim.touching_pairs()) / static_cast<double>(sim.elements().size());
}

void BM_ContactKernel(benchmark::State& state, BedKind kind) {
  const auto tiles = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  Simulation& sim = bed(kind, tiles, threads);
  ContactStore contacts = sim.contacts();  // a private copy: the kernel writes history
  const Executor exec(threads);
  const BodyView body{sim.elements().position, sim.elements().radius, sim.elements().owner,
                      sim.clumps().position,   sim.clumps().velocity, sim.clumps().angular_velocity};
  // Private row sums too (the clumps' own force and torque are the state's).
  std::vector<Vec3> row_force(sim.clumps().size()), row_torque(sim.clumps().size());
  const RowSums sums{
      ClumpRanges{sim.clumps().first_element, sim.clumps().element_count}, row_force, row_torque, {}, {}};
  for (auto _ : state) {
    pair_force_pass<LinearSpringDashpot>(exec, body, sim.params().contact, sim.params().time_step, contacts, sums);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * contacts.size()));
  counters(state, sim);
}

void BM_NeighborBuild(benchmark::State& state, BedKind kind) {
  const auto tiles = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  Simulation& sim = bed(kind, tiles, threads);
  const Executor exec(threads);
  const NeighborInput in{sim.elements().position, sim.elements().radius, sim.elements().owner, sim.clumps().image};
  CellGrid grid;
  PairHistory history;
  keep_pairs_with_history(exec, sim.contacts(), sim.elements().owner, sim.clumps().image, history);
  ContactStore fresh;
  for (auto _ : state) {
    build_contact_list(exec, in, sim.periodic_box(), sim.skin(), grid, history, fresh);
    benchmark::DoNotOptimize(fresh.first.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * sim.elements().size()));
  counters(state, sim);
}

// Ten whole steps per iteration (element-steps/s), with the rebuild rate.
void time_ten_steps(benchmark::State& state, Simulation& sim) {
  const std::uint64_t rebuilds0 = sim.rebuilds();
  for (auto _ : state) sim.step(10);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * 10 * sim.elements().size()));
  state.counters["rebuilds_per_step"] =
      static_cast<double>(sim.rebuilds() - rebuilds0) / static_cast<double>(10 * state.iterations());
  counters(state, sim);
}

void BM_Step(benchmark::State& state, BedKind kind) {
  const auto tiles = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  Simulation& sim = bed(kind, tiles, threads);
  time_ten_steps(state, sim);
}

// --- the peer cases B1 (spheres) and B2 (ten-sphere clumps) -----------------

Simulation& column(BedKind kind, std::size_t elements, Phase phase, int threads) {
  static std::map<std::tuple<int, std::size_t, int, int>, Column> columns;
  auto& slot = columns[{static_cast<int>(kind), elements, static_cast<int>(phase), threads}];
  if (!slot.sim) slot = make_column(ColumnSpec{kind, elements, phase, threads});
  return *slot.sim;
}

BedKind kind_arg(std::int64_t k) { return k == 0 ? BedKind::spheres : BedKind::clumps10; }
Phase phase_arg(std::int64_t k) { return k == 0 ? Phase::settled : Phase::flowing; }

// Arguments: {kind 0 B1 / 1 B2, elements, phase 0 settled / 1 flowing, threads}.
void BM_ColumnStep(benchmark::State& state) {
  Simulation& sim = column(kind_arg(state.range(0)), static_cast<std::size_t>(state.range(1)),
                           phase_arg(state.range(2)), static_cast<int>(state.range(3)));
  time_ten_steps(state, sim);
}

// The clump sums of a step after the pair pass (each clump's columns and walls,
// the pair pass having summed its rows), on the column's current contact
// outputs, without the element sums that only a call's last step writes
// (pairs/s is not the unit: elements/s). The sums go on from what cf and ct
// hold, which each iteration grows; their values do not change the cost.
void BM_Reduction(benchmark::State& state) {
  Simulation& sim = column(kind_arg(state.range(0)), static_cast<std::size_t>(state.range(1)),
                           phase_arg(state.range(2)), static_cast<int>(state.range(3)));
  const Executor exec(static_cast<int>(state.range(3)));
  std::vector<Vec3> cf(sim.clumps().size()), ct(sim.clumps().size());
  for (auto _ : state) {
    reduce_to_clumps_fused(exec, sim.contacts(), sim.wall_forces(), sim.elements().position, sim.clumps().position,
                           ClumpRanges{sim.clumps().first_element, sim.clumps().element_count}, {}, {}, cf, ct,
                           [](std::size_t) {});
    benchmark::DoNotOptimize(cf.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * sim.elements().size()));
  counters(state, sim);
}

// The first half of a step: half kick, drift, element placement and the
// displacement check, on private copies of the stores (elements/s).
void BM_Integration(benchmark::State& state) {
  Simulation& sim = column(kind_arg(state.range(0)), static_cast<std::size_t>(state.range(1)),
                           phase_arg(state.range(2)), static_cast<int>(state.range(3)));
  const Executor exec(static_cast<int>(state.range(3)));
  ClumpStore clumps = sim.clumps();
  ElementStore elements = sim.elements();
  const std::vector<Vec3> reference = elements.position;
  const std::vector<double> margin(clumps.size(), 0.5 * sim.skin());
  const double dt = sim.params().time_step;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        kick_drift_place(exec, clumps, elements, sim.params().gravity, 0.5 * dt, dt, reference, margin));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * sim.elements().size()));
  counters(state, sim);
}

void column_args(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2}) {
    for (int elements : {3000, 30000, 300000})
      for (int phase : {0, 1}) b->Args({0, elements, phase, threads});
    for (int elements : {3000, 30000, 300000}) b->Args({1, elements, 0, threads});
  }
  b->ArgNames({"kind", "elements", "phase", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_ColumnStep)->Apply(column_args);
BENCHMARK(BM_Reduction)->Apply(column_args);
BENCHMARK(BM_Integration)->Apply(column_args);

// Arguments: {tiles of the 3,000-element block, threads}.
void sphere_args(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2})
    for (int tiles : {1, 10, 100}) b->Args({tiles, threads});
  b->ArgNames({"tiles", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}
void clump_args(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2}) b->Args({10, threads});
  b->ArgNames({"tiles", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK_CAPTURE(BM_ContactKernel, spheres, BedKind::spheres)->Apply(sphere_args);
BENCHMARK_CAPTURE(BM_ContactKernel, clumps10, BedKind::clumps10)->Apply(clump_args);
BENCHMARK_CAPTURE(BM_NeighborBuild, spheres, BedKind::spheres)->Apply(sphere_args);
BENCHMARK_CAPTURE(BM_NeighborBuild, clumps10, BedKind::clumps10)->Apply(clump_args);
BENCHMARK_CAPTURE(BM_Step, spheres, BedKind::spheres)->Apply(sphere_args);
BENCHMARK_CAPTURE(BM_Step, clumps10, BedKind::clumps10)->Apply(clump_args);

}  // namespace
}  // namespace regolith::bench

BENCHMARK_MAIN();
