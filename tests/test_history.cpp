// Tangential contact history. The tangential spring is the integral of the
// sliding at the contact; it must start unstretched, and it must survive every
// rebuild of the contact list (new cell grid, re-sorted elements, the pair at a
// new index), so the static friction it carries never drops to zero.
#include "support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <span>
#include <vector>

namespace regolith::test {
namespace {

// Two spheres pressed together along z by an initial overlap, sliding past each
// other along x. The tangential spring is the time integral of the sliding
// velocity of the contact points, v1 - v0 + w1 x (-a n) - w0 x (a n) with arm
// a = r - overlap/2; it is zero at t = 0.
TEST(History, SpringStartsUnstretchedAndIntegratesTheSliding) {
  const double r = 1.0e-4;
  ContactParams c;
  c.kn = 10.0;
  c.kt = 2.5;
  c.cn = 0.0;
  c.ct = 1.0e-5;
  c.friction = 0.5;
  const double dt = 1.0e-7;
  SimulationParams p = quiet_params(dt, c);
  p.max_initial_overlap = 0.05;
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  const TemplateId t = sim.add_template(ClumpTemplate::sphere(r, kDensity));
  const double vt = 0.002;
  sim.add_clump(t, at(Vec3::Zero()));
  sim.add_clump(t, at(Vec3(0.0, 0.0, 1.98 * r), Vec3(vt, 0.0, 0.0)));
  sim.initialize();
  const std::vector<std::size_t> pair = contacts_between(sim, 0, 1);
  ASSERT_EQ(pair.size(), 1u);
  // t = 0: no sliding has happened yet, only the dashpot acts.
  EXPECT_EQ(sim.contacts().tangential_spring[pair[0]], Vec3::Zero());
  EXPECT_NEAR(sim.contacts().force_on_first[pair[0]].x(), c.ct * vt, 1e-12 * c.ct * vt);

  auto sliding = [&] {
    const ClumpStore& cl = sim.clumps();
    const Vec3 d = cl.position[1] - cl.position[0];
    const Vec3 n = d.normalized();
    const double a = r - 0.5 * (2.0 * r - d.norm());
    const Vec3 rel =
        cl.velocity[1] + cl.angular_velocity[1].cross(-a * n) - cl.velocity[0] - cl.angular_velocity[0].cross(a * n);
    return Vec3(rel - rel.dot(n) * n);
  };
  Vec3 expected = Vec3::Zero();
  Vec3 before = sliding();
  double spin = 0.0;
  // 300 steps: less than the quarter normal period (~370 steps) after which the
  // initially compressed pair springs apart and the contact ends.
  for (int k = 0; k < 300; ++k) {
    sim.step();
    const Vec3 now = sliding();
    expected += 0.5 * dt * (before + now);  // trapezoid over the step
    before = now;
    const Vec3& s = sim.contacts().tangential_spring[contacts_between(sim, 0, 1).at(0)];
    EXPECT_LT((s - expected).norm(), 2e-3 * expected.norm()) << "step " << k;
    spin = std::max(spin, sim.clumps().angular_velocity[1].norm() * r / vt);
  }
  EXPECT_GT(spin, 0.05) << "the test should exercise the rotational part of the sliding";
}

struct RollerRun {
  std::vector<double> tangential;  // |tangential force| on the roller, every step
  std::vector<bool> rebuilt;       // a rebuild happened during that step
  std::vector<std::size_t> index;  // the pair's index in the contact list
  std::vector<double> rolling;     // |rolling torque| the pair keeps (with rolling resistance on)
  std::uint64_t rebuilds = 0;
  double speed = 0.0;  // final roller speed
  double time = 0.0;
};

constexpr double kTilt = 10.0 * std::numbers::pi / 180.0;
constexpr double kG = 9.81;

// A sphere rolling from rest on a fixed large sphere (a nearly flat floor)
// under gravity tilted by 10 degrees: static friction 2/7 m g sin(tilt), far
// below mu m g cos(tilt), carried by the tangential spring. The roller's own
// motion triggers the rebuilds. Two fixed spheres elsewhere are a candidate
// pair for the large skin only, so the roller's pair sits at another index.
RollerRun roll(double skin, int steps, double rolling_friction = 0.0) {
  const double r = 1.0e-4;
  const double big = 0.1;
  const double m = sphere_mass(r);
  ContactParams c = table3_contact();
  c.rolling_friction = rolling_friction;
  SimulationParams p = quiet_params(1.0e-6, c);
  p.gravity = kG * Vec3(std::sin(kTilt), 0.0, -std::cos(kTilt));
  p.skin = skin;
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  const TemplateId small = sim.add_template(ClumpTemplate::sphere(r, kDensity));
  const TemplateId floor = sim.add_template(ClumpTemplate::sphere(big, kDensity));
  // Two fixed bystanders, 5e-7 m apart: a candidate pair for the large skin only.
  const double gap = 5.0e-7;
  ClumpInit bystander = at(Vec3(-4.0e-3, 0.0, 2.0e-3));
  bystander.fixed = true;
  sim.add_clump(small, bystander);
  bystander.position.z() += 2.0 * r + gap;
  sim.add_clump(small, bystander);
  ClumpInit base = at(Vec3(0.0, 0.0, -big));
  base.fixed = true;
  sim.add_clump(floor, base);
  sim.add_clump(small, at(Vec3(0.0, 0.0, r - m * kG * std::cos(kTilt) / c.kn)));
  sim.initialize();
  RollerRun run;
  for (int k = 0; k < steps; ++k) {
    const std::uint64_t before = sim.rebuilds();
    sim.step();
    const std::vector<std::size_t> pair = contacts_between(sim, 2, 3);
    EXPECT_EQ(pair.size(), 1u);
    const Vec3 f = sim.contacts().force_on_first.at(pair.at(0));
    const Vec3 n = (sim.elements().position[3] - sim.elements().position[2]).normalized();
    run.tangential.push_back((f - f.dot(n) * n).norm());
    run.rebuilt.push_back(sim.rebuilds() != before);
    run.index.push_back(pair[0]);
    if (sim.contacts().keeps_rolling_torque) run.rolling.push_back(sim.contacts().rolling_torque.at(pair[0]).norm());
  }
  run.rebuilds = sim.rebuilds();
  run.speed = sim.clumps().velocity[3].norm();
  run.time = sim.time();
  return run;
}

// A pair that parts stays in the candidate list until the next rebuild. While
// apart it exerts nothing and carries no spring, so that it starts unstretched
// if it touches again; the pass writes those zeros once, when the pair parts,
// and must never leave a parted pair's old force or spring behind.
TEST(History, ApartPairsHoldZeroSlotsAndNoSpring) {
  constexpr double r = 40e-6;
  SimulationParams p = quiet_params(1e-6, table3_contact());
  p.skin = 2.0 * r;  // wide: pairs part and meet again inside one list
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  const TemplateId sphere = sim.add_template(ClumpTemplate::sphere(r, kDensity));
  const TemplateId clump = sim.add_template(four_sphere_clump(0.6 * r));
  std::mt19937 gen(7);
  // A loose cloud falling in on itself: grains meet, slide, part and meet again.
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y)
      for (int z = 0; z < 2; ++z) {
        const Vec3 at_lattice = 2.3 * r * Vec3(x - 1.5, y - 1.5, z - 0.5);
        const Vec3 v = -0.6 * at_lattice / (2.3 * r) * 0.05 +
                       Vec3(uniform(gen, -0.02, 0.02), uniform(gen, -0.02, 0.02), uniform(gen, -0.02, 0.02));
        sim.add_clump((x + y + z) % 2 ? sphere : clump, at(at_lattice, v, Vec3(0.0, 0.0, uniform(gen, -500, 500))));
      }
  sim.initialize();
  ASSERT_TRUE(q.warnings.empty()) << q.warnings.front();
  std::size_t partings = 0;
  std::size_t apart_checked = 0;
  std::vector<std::uint8_t> touching_before;
  for (int k = 0; k < 4000; ++k) {
    const std::uint64_t rebuilds = sim.rebuilds();
    sim.step();
    const ContactStore& c = sim.contacts();
    const std::span<const Vec3> x = sim.elements().position;
    const std::span<const double> radius = sim.elements().radius;
    std::vector<std::uint8_t> touching(c.size());
    for (std::size_t pair = 0; pair < c.size(); ++pair) {
      const double gap = (x[c.second[pair]] - x[c.first[pair]]).norm() - radius[c.first[pair]] - radius[c.second[pair]];
      touching[pair] = gap < 0.0;
      if (touching[pair]) continue;
      ++apart_checked;
      ASSERT_EQ(c.force_on_first[pair], Vec3::Zero()) << "step " << k << " pair " << pair;
      ASSERT_EQ(c.torque_on_second[pair], Vec3::Zero()) << "step " << k << " pair " << pair;
      ASSERT_EQ(c.tangential_spring[pair], Vec3::Zero()) << "step " << k << " pair " << pair;
      if (sim.rebuilds() == rebuilds && touching_before.size() == c.size() && touching_before[pair]) ++partings;
    }
    touching_before = std::move(touching);
  }
  std::printf("%zu partings inside one list, %zu apart pairs checked, %llu rebuilds\n", partings, apart_checked,
              static_cast<unsigned long long>(sim.rebuilds()));
  EXPECT_GT(partings, 20u) << "the cloud should part pairs within a list";
}

TEST(History, TangentialForceIsContinuousAcrossContactListRebuilds) {
  const int steps = 6000;
  const RollerRun often = roll(1.0e-9, steps);  // rebuilds every few steps
  const RollerRun never = roll(1.0e-4, steps);  // the skin outlasts the run
  EXPECT_EQ(never.rebuilds, 1u) << "the reference run should keep its first contact list";
  EXPECT_GT(often.rebuilds, static_cast<std::uint64_t>(steps / 10));
  bool index_differs = false;
  for (int k = 0; k < steps; ++k) index_differs = index_differs || often.index[k] != never.index[k];
  EXPECT_TRUE(index_differs) << "the pair should sit at different list indices in the two runs";

  const double m = sphere_mass(1.0e-4);
  const double static_friction = 2.0 / 7.0 * m * kG * std::sin(kTilt);
  double worst = 0.0;
  double step_change_rebuild = 0.0;
  double step_change_other = 0.0;
  for (int k = 0; k < steps; ++k) {
    worst = std::max(worst, std::abs(often.tangential[k] - never.tangential[k]) / static_friction);
    if (k == 0) continue;
    const double change = std::abs(often.tangential[k] - often.tangential[k - 1]) / static_friction;
    (often.rebuilt[k] ? step_change_rebuild : step_change_other) =
        std::max(often.rebuilt[k] ? step_change_rebuild : step_change_other, change);
  }
  std::printf(
      "rebuilds %llu vs %llu; max |Ft(often) - Ft(never)| = %.2e of 2/7 m g sin; largest step change %.2e "
      "at rebuilds, %.2e otherwise\n",
      static_cast<unsigned long long>(often.rebuilds), static_cast<unsigned long long>(never.rebuilds), worst,
      step_change_rebuild, step_change_other);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(step_change_rebuild, 0.1) << "the tangential force jumps at a rebuild";
  EXPECT_LE(step_change_rebuild, 1.5 * step_change_other + 1e-12);

  // Rolling without slip down the 10-degree slope: the spring carries
  // 2/7 m g sin(tilt) once the start-up oscillation has died down, and the
  // roller accelerates at 5/7 g sin(tilt).
  double late = 0.0;
  for (int k = steps - 500; k < steps; ++k) late += often.tangential[k] / 500.0;
  std::printf("late tangential force %.4e N, 2/7 m g sin = %.4e N; speed %.5e, 5/7 g sin t = %.5e\n", late,
              static_friction, often.speed, 5.0 / 7.0 * kG * std::sin(kTilt) * often.time);
  EXPECT_LT(relative_error(late, static_friction), 0.05);
  EXPECT_LT(relative_error(often.speed, 5.0 / 7.0 * kG * std::sin(kTilt) * often.time), 0.02);
}

// The rolling torque is history too: with rolling resistance it must survive
// rebuilds as the tangential spring does, and the plain law keeps no column for it.
TEST(History, RollingTorqueIsCarriedAcrossContactListRebuilds) {
  const int steps = 3000;
  const RollerRun often = roll(1.0e-9, steps, 0.05);
  const RollerRun never = roll(1.0e-4, steps, 0.05);
  ASSERT_EQ(never.rebuilds, 1u);
  ASSERT_GT(often.rebuilds, 50u);  // rolling resistance slows the roller: fewer than the plain law's
  ASSERT_EQ(often.rolling.size(), static_cast<std::size_t>(steps));
  ASSERT_EQ(never.rolling.size(), static_cast<std::size_t>(steps));
  const double largest = *std::max_element(never.rolling.begin(), never.rolling.end());
  EXPECT_GT(largest, 0.0) << "the rolling spring should be loaded";
  double worst = 0.0;
  for (int k = 0; k < steps; ++k) worst = std::max(worst, std::abs(often.rolling[k] - never.rolling[k]));
  std::printf("largest rolling torque %.3e N m; largest difference between the runs %.2e of it\n", largest,
              worst / largest);
  EXPECT_LT(worst, 1e-9 * largest);
  EXPECT_TRUE(roll(1.0e-9, 10).rolling.empty()) << "the plain law should keep no rolling-torque column";
}

}  // namespace
}  // namespace regolith::test
