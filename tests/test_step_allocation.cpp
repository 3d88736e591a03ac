// Simulation::step must not allocate between contact-list rebuilds: a step that
// calls the heap costs a lock or a page fault at best and makes the timing of a
// sweep depend on the allocator. Every call of the global operator new in this
// test program is counted; steps without a rebuild must make none, for a bed of
// clumps in a box with walls, a removed gate and a periodic axis, at 1 and 2
// threads. (Rebuilds resize the list and may allocate; they are not counted.)
// Found by it: the staleness reduction's partial results and the string of
// step()'s own argument check were allocated on every step.
#include "support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>

namespace {
std::atomic<std::size_t> heap_calls{0};
}  // namespace

// These replace the global operators, so free() does match this operator new
// (malloc); GCC's -Wmismatched-new-delete cannot see that once it inlines them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  heap_calls.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace regolith::test {
namespace {

void expect_steps_without_heap(int threads) {
  SimulationParams p = quiet_params(2.0e-7, table3_contact());
  p.gravity = Vec3(0.0, 0.0, -9.81);
  p.threads = threads;
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  const double r = 3.0e-5;
  const TemplateId shape = sim.add_template(four_sphere_clump(r));
  const std::array<Vec3, 1> centre{Vec3::Zero()};
  const std::array<double, 1> ball_radius{0.9 * r};
  const TemplateId ball = sim.add_template(ClumpTemplate::from_spheres(centre, ball_radius, kDensity));
  // Enough clumps for the loops over clumps to run in several chunks at 2
  // threads (1,200 clumps, about 3,200 elements).
  const int nx = 12, ny = 10, nz = 10;
  const double a = 4.0 * r;
  const double gate_opens = 300 * p.time_step;  // s, inside the measured steps
  sim.add_wall(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ()));
  sim.add_wall(plane_wall("back", Vec3::Zero(), Vec3::UnitX()));
  sim.add_wall(plane_wall("gate", Vec3((nx + 0.5) * 1.2 * a, 0.0, 0.0), -Vec3::UnitX(), gate_opens));
  sim.set_periodic(1, 0.0, ny * 1.2 * a);

  std::mt19937 gen(5);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        ClumpInit init = at(Vec3((i + 1.0) * a * 1.2, (j + 0.5) * a * 1.2, (k + 0.6) * a),
                            Vec3(uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0)),
                            Vec3(uniform(gen, -2e3, 2e3), uniform(gen, -2e3, 2e3), uniform(gen, -2e3, 2e3)));
        init.orientation =
            Quat(uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0))
                .normalized();
        sim.add_clump((i + j + k) % 3 == 0 ? ball : shape, init);
      }
  sim.initialize();
  sim.step(200);  // past the first rebuilds' growth of the list

  std::size_t measured = 0;
  std::size_t steps_that_allocated = 0;
  for (int s = 0; s < 600; ++s) {
    const std::uint64_t rebuilds = sim.rebuilds();
    const std::size_t before = heap_calls.load();
    sim.step(1);
    const std::size_t calls = heap_calls.load() - before;
    if (sim.rebuilds() != rebuilds) continue;
    ++measured;
    steps_that_allocated += calls > 0;
  }
  EXPECT_GT(sim.time(), gate_opens);
  EXPECT_GT(measured, 300u);
  EXPECT_GT(sim.touching_pairs(), 0u);
  EXPECT_EQ(steps_that_allocated, 0u) << "of " << measured << " steps without a rebuild, at " << threads
                                      << " thread(s)";
}

TEST(StepAllocation, StepsBetweenRebuildsMakeNoHeapCallsOneThread) { expect_steps_without_heap(1); }
TEST(StepAllocation, StepsBetweenRebuildsMakeNoHeapCallsTwoThreads) { expect_steps_without_heap(2); }

}  // namespace
}  // namespace regolith::test
