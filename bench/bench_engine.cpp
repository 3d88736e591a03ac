// Google Benchmark suite of the engine on settled beds: the contact force
// kernel alone (pairs/s), the neighbour-list build, and a whole step
// (element-steps/s), for 3k/30k/300k spheres and 3,000 ten-sphere clumps.
// Run by bench/run.sh, which keeps the JSON output.
#include "bench/beds.hpp"
#include "kernels/contact_models.hpp"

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
  for (auto _ : state) {
    pair_force_pass<LinearSpringDashpot>(exec, body, sim.params().contact, sim.params().time_step, contacts);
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
  ContactStore fresh;
  for (auto _ : state) {
    build_contact_list(exec, in, sim.periodic_box(), sim.skin(), grid, sim.contacts(), fresh);
    benchmark::DoNotOptimize(fresh.first.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * sim.elements().size()));
  counters(state, sim);
}

void BM_Step(benchmark::State& state, BedKind kind) {
  const auto tiles = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  Simulation& sim = bed(kind, tiles, threads);
  const std::uint64_t rebuilds0 = sim.rebuilds();
  for (auto _ : state) sim.step(10);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * 10 * sim.elements().size()));
  state.counters["rebuilds_per_step"] =
      static_cast<double>(sim.rebuilds() - rebuilds0) / static_cast<double>(10 * state.iterations());
  counters(state, sim);
}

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
