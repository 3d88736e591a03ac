// Normal impact against the paper's Eq. 2: a linear spring-dashpot contact of
// stiffness kn and damping cn between bodies of reduced mass m is a damped
// oscillator; the contact lasts half a damped period, pi / omega_d, and the
// rebound speed is e = exp(-h pi / sqrt(1 - h^2)) of the approach speed, with
// h = cn / (2 sqrt(kn m)).
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace regolith::test {
namespace {

constexpr double kPi = std::numbers::pi;

double eq2_restitution(double h) { return std::exp(-h * kPi / std::sqrt(1.0 - h * h)); }

struct ImpactResult {
  double restitution;   // separation speed / approach speed
  double duration;      // s, time the pair force is non-zero
  double momentum_err;  // |p_after - p_before| / |p_before|
};

// Sphere 1 (radius r1) moves at v0 along +x towards sphere 2 (radius r2) at rest.
ImpactResult sphere_sphere_impact(double r1, double r2, double h, double kn, double dt, double v0) {
  const double m1 = sphere_mass(r1);
  const double m2 = sphere_mass(r2);
  const double m_eff = m1 * m2 / (m1 + m2);
  ContactParams c;
  c.kn = kn;
  c.cn = 2.0 * h * std::sqrt(kn * m_eff);
  c.kt = 0.0;
  c.ct = 0.0;
  c.friction = 0.0;
  QuietSimulation q(quiet_params(dt, c));
  Simulation& sim = q.sim;
  const TemplateId t1 = sim.add_template(ClumpTemplate::sphere(r1, kDensity));
  const TemplateId t2 = sim.add_template(ClumpTemplate::sphere(r2, kDensity));
  const double gap = 20.0 * v0 * dt;  // contact starts after ~20 steps
  sim.add_clump(t1, at(Vec3::Zero(), Vec3(v0, 0.0, 0.0)));
  sim.add_clump(t2, at(Vec3(r1 + r2 + gap, 0.0, 0.0)));
  sim.initialize();

  std::size_t touching_steps = 0;
  bool started = false;
  const std::size_t max_steps = 200000;
  for (std::size_t k = 0; k < max_steps; ++k) {
    sim.step();
    const bool touching = pair_force_on_first(sim, 0, 1).squaredNorm() > 0.0;
    if (touching) {
      started = true;
      ++touching_steps;
    } else if (started) {
      break;
    }
  }
  EXPECT_TRUE(started) << "the spheres never touched";
  EXPECT_EQ(sim.touching_pairs(), 0u) << "the contact did not end within " << max_steps << " steps";
  const ClumpStore& cl = sim.clumps();
  const double separation_speed = cl.velocity[1].x() - cl.velocity[0].x();
  const double p_before = m1 * v0;
  const Vec3 p_after = cl.mass[0] * cl.velocity[0] + cl.mass[1] * cl.velocity[1];
  return {separation_speed / v0, static_cast<double>(touching_steps) * dt,
          (p_after - Vec3(p_before, 0.0, 0.0)).norm() / p_before};
}

TEST(Restitution, SphereSphereNormalImpactMatchesEq2OverRangeOfDampingRatios) {
  const double r1 = 1.0e-4;
  const double r2 = 0.7e-4;  // unequal, so the reduced mass m1 m2 / (m1 + m2) matters
  const double kn = 10.0;
  const double m_eff = sphere_mass(r1) * sphere_mass(r2) / (sphere_mass(r1) + sphere_mass(r2));
  const double omega0 = std::sqrt(kn / m_eff);
  const double dt = kPi / omega0 / 1000.0;  // >= 1000 steps per contact
  for (double h : {0.05, 0.1, 0.2, 0.3, 0.45, 0.6}) {
    SCOPED_TRACE("h = " + std::to_string(h));
    const ImpactResult r = sphere_sphere_impact(r1, r2, h, kn, dt, 0.01);
    const double e = eq2_restitution(h);
    const double duration = kPi / (omega0 * std::sqrt(1.0 - h * h));
    EXPECT_LT(relative_error(r.restitution, e), 0.01) << "measured e " << r.restitution << ", Eq. 2 gives " << e;
    EXPECT_LT(relative_error(r.duration, duration), 0.01)
        << "contact lasted " << r.duration << " s, pi/omega_d = " << duration << " s";
    EXPECT_LT(r.momentum_err, 1e-12);
    std::printf("h %.2f: e %.6f (Eq. 2 %.6f, rel err %.2e), duration rel err %.2e, steps %.0f\n", h, r.restitution, e,
                relative_error(r.restitution, e), relative_error(r.duration, duration), r.duration / dt);
  }
}

TEST(Restitution, UndampedSphereSphereImpactIsElastic) {
  const double r = 1.0e-4;
  const double m_eff = 0.5 * sphere_mass(r);
  const double omega0 = std::sqrt(10.0 / m_eff);
  const ImpactResult res = sphere_sphere_impact(r, r, 0.0, 10.0, kPi / omega0 / 1000.0, 0.01);
  EXPECT_NEAR(res.restitution, 1.0, 1e-4);
  std::printf("undamped: e - 1 = %.2e\n", res.restitution - 1.0);
  EXPECT_LT(relative_error(res.duration, kPi / omega0), 0.01);
}

// A sphere dropped onto a floor: the wall is immovable, so m in Eq. 2 is the sphere's own mass.
TEST(Restitution, SphereWallNormalImpactMatchesEq2WithGrainMass) {
  const double r = 1.0e-4;
  const double m = sphere_mass(r);
  const double kn = 10.0;
  const double omega0 = std::sqrt(kn / m);
  const double dt = kPi / omega0 / 1000.0;
  const double v0 = 0.01;
  for (double h : {0.05, 0.3, 0.6}) {
    SCOPED_TRACE("h = " + std::to_string(h));
    ContactParams c;
    c.kn = kn;
    c.cn = 2.0 * h * std::sqrt(kn * m);
    c.kt = 0.0;
    c.ct = 0.0;
    c.friction = 0.0;
    QuietSimulation q(quiet_params(dt, c));
    Simulation& sim = q.sim;
    sim.add_clump(sim.add_template(ClumpTemplate::sphere(r, kDensity)),
                  at(Vec3(0.0, 0.0, r + 20.0 * v0 * dt), Vec3(0.0, 0.0, -v0)));
    Wall floor;
    floor.name = "floor";
    sim.add_wall(floor);
    sim.initialize();
    std::size_t touching_steps = 0;
    bool started = false;
    for (int k = 0; k < 100000; ++k) {
      sim.step();
      const bool touching = sim.clumps().force[0].squaredNorm() > 0.0;
      if (touching) {
        started = true;
        ++touching_steps;
      } else if (started) {
        break;
      }
    }
    ASSERT_TRUE(started);
    const double e = sim.clumps().velocity[0].z() / v0;
    const double duration = kPi / (omega0 * std::sqrt(1.0 - h * h));
    EXPECT_LT(relative_error(e, eq2_restitution(h)), 0.01) << "measured e " << e;
    std::printf("wall h %.2f: e %.6f (Eq. 2 %.6f, rel err %.2e), duration rel err %.2e\n", h, e, eq2_restitution(h),
                relative_error(e, eq2_restitution(h)),
                relative_error(static_cast<double>(touching_steps) * dt, duration));
    EXPECT_LT(relative_error(static_cast<double>(touching_steps) * dt, duration), 0.01);
  }
}

}  // namespace
}  // namespace regolith::test
