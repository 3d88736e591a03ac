// A sphere launched sliding (speed v0, no spin) on a frictional floor. Friction
// at the contact point is the only horizontal force, so the angular momentum
// about that point, m v r + I omega, is conserved; with I = 2/5 m r^2 the sphere
// ends rolling without slip (omega r = v) at v = 5/7 v0, whatever the friction
// law, once the slip has stopped.
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace regolith::test {
namespace {

struct RollResult {
  double v;            // final centre speed along x
  double omega_r;      // final omega_y * r
  double max_speed;    // largest |v| seen, a bound against blow-up
  bool finite = true;  // every force stayed finite
};

RollResult slide_to_roll(const ContactParams& c, double dt, int steps) {
  const double r = 1.0e-4;
  const double m = sphere_mass(r);
  const double g = 9.81;
  const double v0 = 0.01;
  SimulationParams p = quiet_params(dt, c);
  p.gravity = Vec3(0.0, 0.0, -g);
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  // Start at the static overlap m g / kn so there is no normal bounce.
  sim.add_clump(sim.add_template(ClumpTemplate::sphere(r, kDensity)),
                at(Vec3(0.0, 0.0, r - m * g / c.kn), Vec3(v0, 0.0, 0.0)));
  Wall floor;
  floor.name = "floor";
  sim.add_wall(floor);
  sim.initialize();
  RollResult res{};
  for (int k = 0; k < steps; ++k) {
    sim.step();
    const Vec3& f = sim.clumps().force[0];
    res.finite = res.finite && f.allFinite();
    res.max_speed = std::max(res.max_speed, sim.clumps().velocity[0].norm());
  }
  res.v = sim.clumps().velocity[0].x() / v0;
  res.omega_r = sim.clumps().angular_velocity[0].y() * r / v0;
  return res;
}

ContactParams rolling_contact() {
  ContactParams c;
  c.kn = 10.0;
  c.cn = 2.0e-5;
  c.kt = 2.5;
  // Tangential damping ratio ~0.2 on the contact-point mass m/3.5, so the stick
  // oscillation left when slip stops dies out within the run.
  c.ct = 4.0e-5;
  c.friction = 0.5;
  return c;
}

TEST(Rolling, SlidingSphereEndsRollingWithFiveSeventhsOfLaunchSpeed) {
  // Slip stops after 2 v0 / (7 mu g) = 0.58 ms; run 10 ms.
  const RollResult r = slide_to_roll(rolling_contact(), 1.0e-6, 10000);
  std::printf("v/v0 = %.6f (5/7 = %.6f), omega r / v0 = %.6f\n", r.v, 5.0 / 7.0, r.omega_r);
  ASSERT_TRUE(r.finite);
  EXPECT_LT(relative_error(r.v, 5.0 / 7.0), 0.01);
  EXPECT_LT(relative_error(r.omega_r, r.v), 0.01) << "not rolling without slip";
  EXPECT_LE(r.max_speed, 0.01 * (1.0 + 1e-9)) << "friction must never speed the sphere up";
}

TEST(Rolling, SlidingPhaseDeceleratesAtMuG) {
  // While sliding, the friction force is mu m g: v(t) = v0 - mu g t, omega r = 5/2 mu g t.
  const ContactParams c = rolling_contact();
  const double t = 2.0e-4;  // well before slip stops at 0.58 ms
  const RollResult r = slide_to_roll(c, 1.0e-6, 200);
  const double g = 9.81;
  const double v0 = 0.01;
  EXPECT_LT(relative_error(r.v * v0, v0 - c.friction * g * t), 2e-3);
  EXPECT_LT(relative_error(r.omega_r * v0, 2.5 * c.friction * g * t), 2e-2);
}

// A purely viscous tangential law (kt = 0, ct > 0) is accepted by validation
// (kt >= 0); the sliding cap must not divide by kt.
TEST(Rolling, ViscousTangentialLawWithZeroSpringStaysFiniteAndRolls) {
  ContactParams c = rolling_contact();
  c.kt = 0.0;
  c.ct = 4.0e-5;
  const RollResult r = slide_to_roll(c, 1.0e-6, 10000);
  ASSERT_TRUE(r.finite) << "tangential force became NaN/inf";
  EXPECT_LT(relative_error(r.v, 5.0 / 7.0), 0.01);
  EXPECT_LT(relative_error(r.omega_r, r.v), 0.01);
}

}  // namespace
}  // namespace regolith::test
