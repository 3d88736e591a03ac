// The step's wall-time breakdown (engine/step_timings.hpp): it counts the steps
// taken, its parts add up to no more than the time spent in step(), and a part
// that did not run (a rebuild, for a system that never moves) stays at zero.
#include "support.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace regolith::test {
namespace {

TEST(StepTimings, PartsAddUpToTheStepsWallTime) {
  QuietSimulation q(quiet_params(1.0e-6, table3_contact()));
  Simulation& sim = q.sim;
  const double r = 5.0e-5;
  const TemplateId shape = sim.add_template(four_sphere_clump(r));
  // Four clumps in a row, neighbours moving at 5 m/s in opposite directions:
  // the first rebuilds come within a few hundred steps.
  for (int k = 0; k < 4; ++k)
    sim.add_clump(shape, at(Vec3(k * 8.0 * r, 0.0, 0.0), Vec3((k % 2 ? 1.0 : -1.0) * 5.0, 0.0, 0.0)));
  sim.initialize();
  const auto start = std::chrono::steady_clock::now();
  sim.step(600);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const StepTimings& t = sim.step_timings();
  EXPECT_EQ(t.steps, 600u);
  ASSERT_GT(sim.rebuilds(), 1u);
  EXPECT_GT(t.rebuild, 0.0);
  EXPECT_GT(t.integrate, 0.0);
  EXPECT_GT(t.pairs, 0.0);
  EXPECT_GT(t.finish, 0.0);
  EXPECT_LE(t.total(), wall);
  const StepTimings before = t;
  sim.step(10);
  const StepTimings last = sim.step_timings() - before;
  EXPECT_EQ(last.steps, 10u);
  EXPECT_GE(last.total(), 0.0);
}

TEST(StepTimings, NoRebuildTimeWithoutARebuild) {
  QuietSimulation q(quiet_params(1.0e-6, table3_contact()));
  Simulation& sim = q.sim;
  const double r = 5.0e-5;
  const TemplateId shape = sim.add_template(four_sphere_clump(r));
  sim.add_clump(shape, at(Vec3::Zero()));
  sim.add_clump(shape, at(Vec3(8.0 * r, 0.0, 0.0)));
  sim.initialize();
  const std::uint64_t rebuilds = sim.rebuilds();
  sim.step(200);
  ASSERT_EQ(sim.rebuilds(), rebuilds);  // nothing moves: the first list stays valid
  EXPECT_EQ(sim.step_timings().rebuild, 0.0);
  EXPECT_EQ(sim.step_timings().steps, 200u);
}

}  // namespace
}  // namespace regolith::test
