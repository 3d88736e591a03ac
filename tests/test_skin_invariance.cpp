// The Verlet skin is a performance setting only: runs with a thin and a thick
// skin must be bitwise identical: the contact list holds every touching pair
// either way (apart pairs add exact zeros), and the fused wall pass skips only
// walls an element cannot reach before the next rebuild. With a periodic axis
// too: positions are never wrapped at a rebuild (the search bins them into the
// box), so the moments of the rebuilds round nothing. Clumps of four spheres take
// the clump-first contact search; the box has plain walls and a bounded plate.
#include "support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace regolith::test {
namespace {

struct RunResult {
  ClumpStore clumps;
  std::uint64_t rebuilds = 0;
  std::size_t wall_touches = 0;  // samples (every 100 steps) x elements with a force
  std::size_t outside = 0;       // clumps whose centre ends beyond the periodic box
};

// With periodic_y, y is periodic instead of walled.
RunResult run_box(double skin, bool periodic_y = false) {
  SimulationParams p = quiet_params(2.0e-7, table3_contact());
  p.gravity = Vec3(0.0, 0.0, -9.81);
  p.skin = skin;
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  const double r = 3.0e-5;
  const TemplateId shape = sim.add_template(four_sphere_clump(r));

  const double side = 1.5e-3;
  sim.add_wall(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ()));
  sim.add_wall(plane_wall("x0", Vec3::Zero(), Vec3::UnitX()));
  sim.add_wall(plane_wall("x1", Vec3(side, 0.0, 0.0), -Vec3::UnitX()));
  if (periodic_y) {
    sim.set_periodic(1, 0.0, side);
  } else {
    sim.add_wall(plane_wall("y0", Vec3::Zero(), Vec3::UnitY()));
    sim.add_wall(plane_wall("y1", Vec3(0.0, side, 0.0), -Vec3::UnitY()));
  }
  // A shelf: a plate across part of the box, hit from above and at its rim.
  Wall shelf = plane_wall("shelf", Vec3(0.0, 0.0, 0.35 * side), Vec3::UnitZ());
  shelf.lo = Vec3(0.0, 0.0, 0.35 * side);
  shelf.hi = Vec3(0.45 * side, side, 0.35 * side);
  sim.add_wall(shelf);

  std::mt19937 gen(17);
  const double a = 5.0 * r;
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) {
        ClumpInit init = at(Vec3((i + 1.0) * a * 1.3, (j + 1.0) * a * 1.3, 0.45 * side + (k + 0.5) * a),
                            Vec3(uniform(gen, -0.3, 0.3), uniform(gen, -0.3, 0.3), uniform(gen, -0.3, 0.3)),
                            Vec3(uniform(gen, -2e3, 2e3), uniform(gen, -2e3, 2e3), uniform(gen, -2e3, 2e3)));
        init.orientation =
            Quat(uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0))
                .normalized();
        sim.add_clump(shape, init);
      }
  sim.initialize();
  RunResult out;
  for (int s = 0; s < 200; ++s) {
    sim.step(100);
    for (std::size_t e = 0; e < sim.elements().size(); ++e) {
      // Pair or wall contact.
      out.wall_touches += sim.elements().force[e].squaredNorm() > 0.0;
    }
  }
  out.clumps = sim.clumps();
  out.rebuilds = sim.rebuilds();
  for (const Vec3& x : out.clumps.position) out.outside += x.y() < 0.0 || x.y() >= side;
  return out;
}

void expect_same_clumps(const ClumpStore& a, const ClumpStore& b) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a.position[k], b.position[k]) << "clump " << k;
    ASSERT_EQ(a.velocity[k], b.velocity[k]) << "clump " << k;
    ASSERT_EQ(a.angular_velocity[k], b.angular_velocity[k]) << "clump " << k;
    ASSERT_EQ(a.orientation[k].coeffs(), b.orientation[k].coeffs()) << "clump " << k;
  }
}

TEST(SkinInvariance, ThinAndThickSkinGiveBitwiseTheSameRunWithoutPeriodicAxes) {
  const RunResult thin = run_box(1.0e-7);
  const RunResult thick = run_box(2.0e-5);
  std::printf("rebuilds: thin skin %llu, thick skin %llu; element-steps with a force %zu\n",
              static_cast<unsigned long long>(thin.rebuilds), static_cast<unsigned long long>(thick.rebuilds),
              thin.wall_touches);
  // The set-up must exercise what it claims: many more rebuilds with the thin
  // skin, and contacts throughout.
  EXPECT_GT(thin.rebuilds, 4 * thick.rebuilds);
  EXPECT_GT(thin.wall_touches, 300u);
  EXPECT_EQ(thin.wall_touches, thick.wall_touches);
  expect_same_clumps(thin.clumps, thick.clumps);
}

TEST(SkinInvariance, ThinAndThickSkinGiveBitwiseTheSameRunAcrossAPeriodicAxis) {
  const RunResult thin = run_box(1.0e-7, true);
  const RunResult thick = run_box(2.0e-5, true);
  std::printf("periodic y: rebuilds thin %llu, thick %llu; %zu clumps end beyond the box\n",
              static_cast<unsigned long long>(thin.rebuilds), static_cast<unsigned long long>(thick.rebuilds),
              thin.outside);
  EXPECT_GT(thin.rebuilds, 4 * thick.rebuilds);
  EXPECT_GT(thin.outside, 20u) << "clumps should cross the periodic boundary";
  EXPECT_EQ(thin.wall_touches, thick.wall_touches);
  expect_same_clumps(thin.clumps, thick.clumps);
}

// Rebuild schedule. Each clump has a margin, its share of the cut-off beyond
// touching: half the skin, or for a fast clump what it covers in 50 steps at
// its speed at the rebuild, at most sixteen skins for a clump of several
// spheres and two for a lone sphere. The list goes stale when two
// clumps may have closed their gap by their two margins, i.e. when the two
// largest (displacement - margin) sum to zero or more.
struct MoverRun {
  std::uint64_t rebuilds = 0;
  double travel = 0.0;        // of sphere 0, m
  bool always_listed = true;  // every touching pair was in the list at every step
  double speed_after = 0.0;   // x velocity of sphere 0 at the end
};

constexpr double kSkin = 1.0e-6;
constexpr double kStep = 1.0e-7;

// Spheres of radius r on a row along x, 10 r apart, moving along x at `speeds`
// (no gravity, no walls); with `pairs`, clumps of two such spheres side by side
// along y instead.
MoverRun run_movers(const std::vector<double>& speeds, std::size_t steps, bool pairs = false) {
  SimulationParams p = quiet_params(kStep, table3_contact());
  p.skin = kSkin;
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  const double r = 3.0e-5;
  const std::array<Vec3, 2> centres{Vec3(0.0, -0.6 * r, 0.0), Vec3(0.0, 0.6 * r, 0.0)};
  const std::array<double, 2> radii{r, r};
  const TemplateId ball = sim.add_template(pairs ? ClumpTemplate::from_spheres(centres, radii, kDensity)
                                                 : ClumpTemplate::sphere(r, kDensity));
  for (std::size_t k = 0; k < speeds.size(); ++k)
    sim.add_clump(ball, at(Vec3(10.0 * r * static_cast<double>(k), 0.0, 0.0), Vec3(speeds[k], 0.0, 0.0)));
  sim.initialize();
  const double x0 = sim.clumps().position[0].x();
  MoverRun out;
  for (std::size_t s = 0; s < steps; ++s) {
    sim.step();
    const auto& x = sim.elements().position;
    const auto& owner = sim.elements().owner;
    for (ElementId a = 0; a < x.size(); ++a)
      for (ElementId b = a + 1; b < x.size(); ++b)
        if (owner[a] != owner[b] && (x[a] - x[b]).norm() < 2.0 * r && contacts_between(sim, a, b).empty())
          out.always_listed = false;
  }
  out.rebuilds = sim.rebuilds();
  out.travel = std::abs(sim.clumps().position[0].x() - x0);
  out.speed_after = sim.clumps().velocity[0].x();
  return out;
}

// One sphere moves among resting ones, whose margins are half the skin: the
// list lasts until it has moved its own margin plus theirs. It moves less than
// 200 um, so it does not reach the next sphere (gap 240 um).
void expect_lone_mover_interval(double speed, double margin, bool pairs = false) {
  const auto steps = static_cast<std::size_t>(200e-6 / (speed * kStep));
  const MoverRun run = run_movers({speed, 0.0, 0.0}, steps, pairs);
  const double per_rebuild = margin + 0.5 * kSkin;
  std::printf("speed %.2f m/s: travel %.3g um, %llu rebuilds after the first, %.3g expected\n", speed, run.travel * 1e6,
              static_cast<unsigned long long>(run.rebuilds - 1), run.travel / per_rebuild);
  // Each rebuild comes at the first step past the margin: up to one step's travel late.
  const double expected = run.travel / per_rebuild;
  EXPECT_NEAR(static_cast<double>(run.rebuilds - 1), expected, 1.0 + expected * speed * kStep / per_rebuild);
  EXPECT_TRUE(run.always_listed);
}

TEST(RebuildSchedule, ASlowLoneMoverRebuildsOncePerSkinOfTravel) {
  expect_lone_mover_interval(0.05, 0.5 * kSkin);  // 50 steps cover 0.25 um: the margin stays half the skin
}

TEST(RebuildSchedule, AFastLoneMoverGetsTheMarginItCoversInFiftySteps) {
  expect_lone_mover_interval(0.3, 50.0 * kStep * 0.3);        // 1.5 um
  expect_lone_mover_interval(1.0, 2.0 * kSkin);               // 5 um, capped at two skins for a lone sphere
  expect_lone_mover_interval(1.0, 50.0 * kStep * 1.0, true);  // 5 um for a clump of two spheres
  expect_lone_mover_interval(4.0, 16.0 * kSkin, true);        // 20 um, capped at sixteen skins for a clump
}

TEST(RebuildSchedule, TwoMoversHeadOnStayListedAndMeet) {
  // Spheres 0 and 1 close head on at 2 x 0.15 m/s: their gap of 8 r = 240 um
  // shuts after 8,000 steps, and the list must hold them before they touch.
  const MoverRun run = run_movers({0.15, -0.15, 0.0}, 10000);
  std::printf("%llu rebuilds after the first, speed after %.3g m/s\n",
              static_cast<unsigned long long>(run.rebuilds - 1), run.speed_after);
  EXPECT_TRUE(run.always_listed);
  EXPECT_LT(run.speed_after, -0.05) << "sphere 0 should have bounced off sphere 1";
  // Both close at once: a rebuild each time each has moved its margin (0.75 um).
  EXPECT_GT(static_cast<double>(run.rebuilds - 1), 0.8 * 8000.0 * 0.15 * kStep / 0.75e-6);
}

}  // namespace
}  // namespace regolith::test
