// The optional contact terms against analytical results.
// Rolling resistance: a sphere rolling without slip on a floor, once its
// rolling spring has reached the plastic limit M = mu_r r m g, decelerates at
// a = M / (r (m + I / r^2)) = mu_r g / 1.4 and stops after v0 / a; without the
// term it keeps rolling. The couple on a pair is equal and opposite.
// Cohesion: a sphere on a floor in zero gravity sinks to the overlap where the
// spring balances the pull-off force, delta = 2 pi w r / kn; pulled away by a
// body force it stays attached below the pull-off force and leaves above it.
// With a neck (contact.cohesion_range = lambda), two spheres separating from
// contact lose the neck's work pi w lambda R*^2: they leave with
// v^2 = v0^2 - 2 W / mu, or, with less than W, stay within the neck's reach.
#include "kernels/contact_models.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace regolith::test {
namespace {

ContactParams rolling_law(double mu_r) {
  ContactParams c = table3_contact();
  c.cn = 2.0e-5;
  c.ct = 4.0e-5;  // damps the stick oscillation at the contact point
  c.friction = 0.8;
  c.rolling_friction = mu_r;
  return c;
}

struct Rolled {
  double stop_time = -1.0;  // first time the centre speed fell below 1 % of v0
  double final_speed = 0.0;
};

Rolled roll(double mu_r, double v0, double duration) {
  const double r = 1.0e-4, g = 9.81, dt = 1.0e-6;
  const ContactParams c = rolling_law(mu_r);
  SimulationParams p = quiet_params(dt, c);
  p.gravity = Vec3(0, 0, -g);
  QuietSimulation q(p);
  const double m = sphere_mass(r);
  // Rolling without slip from the start, at the static overlap.
  q.sim.add_clump(q.sim.add_template(ClumpTemplate::sphere(r, kDensity)),
                  at(Vec3(0, 0, r - m * g / c.kn), Vec3(v0, 0, 0), Vec3(0, v0 / r, 0)));
  Wall floor;
  floor.name = "floor";
  q.sim.add_wall(floor);
  q.sim.initialize();
  Rolled out;
  const auto steps = static_cast<int>(duration / dt);
  for (int k = 0; k < steps; ++k) {
    q.sim.step();
    if (out.stop_time < 0 && q.sim.clumps().velocity[0].x() < 0.01 * v0) out.stop_time = q.sim.time();
  }
  out.final_speed = q.sim.clumps().velocity[0].norm();
  return out;
}

TEST(RollingResistance, SphereStopsAtTheAnalyticalTime) {
  const double v0 = 0.01, mu_r = 0.1;
  const double expected = v0 / (mu_r * 9.81 / 1.4);  // 0.0143 s
  const Rolled r = roll(mu_r, v0, 1.5 * expected);
  ASSERT_GT(r.stop_time, 0.0) << "never stopped";
  EXPECT_NEAR(r.stop_time, expected, 0.05 * expected);
  // Stopped: it only rocks in its rolling spring (type C without its viscous part).
  EXPECT_LT(r.final_speed, 0.05 * v0);
}

TEST(RollingResistance, WithoutTheTermTheSphereRollsOn) {
  const Rolled r = roll(0.0, 0.01, 0.02);
  EXPECT_LT(r.stop_time, 0.0);
  EXPECT_NEAR(r.final_speed, 0.01, 1e-4);
}

TEST(RollingResistance, PairCoupleIsEqualAndOppositeAndCapped) {
  ContactParams c = rolling_law(0.2);
  const ContactGeometry g{Vec3::UnitX(), 1e-6, 0.5e-4};
  ContactHistory h;
  const LinearWithTerms<true, false> model;
  ContactForce f{};
  for (int k = 0; k < 2000; ++k)  // j spins about y relative to i: the spring loads up to its cap
    f = model(g, PairKinematics{Vec3::Zero(), Vec3(0, 50.0, 0)}, c, 1e-6, h);
  const double fn = c.kn * g.overlap;
  EXPECT_NEAR(f.couple_on_i.norm(), c.rolling_friction * g.effective_radius * fn, 1e-15);
  EXPECT_GT(f.couple_on_i.y(), 0.0);           // resists i rolling on j
  EXPECT_NEAR(f.couple_on_i.x(), 0.0, 1e-20);  // no twisting couple
}

double sink(double w, double up_gravity, double steps, double& final_z, double start_overlap = 1e-9) {
  const double r = 1.0e-4, dt = 1.0e-6;
  ContactParams c = table3_contact();
  c.cohesion = w;
  c.cn = 2.0e-5;
  SimulationParams p = quiet_params(dt, c);
  p.gravity = Vec3(0, 0, up_gravity);
  QuietSimulation q(p);
  q.sim.add_clump(q.sim.add_template(ClumpTemplate::sphere(r, kDensity)), at(Vec3(0, 0, r - start_overlap)));
  Wall floor;
  floor.name = "floor";
  q.sim.add_wall(floor);
  q.sim.initialize();
  q.sim.step(static_cast<std::size_t>(steps));
  final_z = q.sim.clumps().position[0].z();
  return r - final_z;  // overlap
}

TEST(Cohesion, SphereSinksToTheBalanceOfSpringAndPullOff) {
  const double r = 1.0e-4, w = 1.0e-3;
  const double expected = 2.0 * std::numbers::pi * w * r / 10.0;  // 6.3e-8 m
  double z = 0.0;
  const double overlap = sink(w, 0.0, 100000, z);
  EXPECT_NEAR(overlap, expected, 0.01 * expected);
}

TEST(Cohesion, PullOffForceDecidesWhetherTheSphereLeaves) {
  const double r = 1.0e-4, w = 1.0e-5;
  const double pull_off = 2.0 * std::numbers::pi * w * r;  // 6.3e-9 N
  const double g_off = pull_off / sphere_mass(r);          // body acceleration that matches it
  const double kn = 10.0;
  double z = 0.0;
  // Each starts where the spring balances the pull-off with no load (the term
  // has no range beyond contact, so a sphere arriving with speed could bounce off).
  sink(w, 0.8 * g_off, 100000, z, 0.2 * pull_off / kn);
  EXPECT_LT(z, r) << "left the floor below the pull-off force";
  sink(w, 1.25 * g_off, 100000, z, pull_off / kn);
  EXPECT_GT(z, 1.01 * r) << "stayed on the floor above the pull-off force";
}

struct Separation {
  double final_speed;  // relative, along the line of centres
  double max_gap;      // between the surfaces
};

// Two equal spheres whose surfaces are 1 nm apart, separating at v0, no gravity.
Separation separate(double w, double lambda, double v0) {
  const double r = 1.0e-4;
  ContactParams c = table3_contact();
  c.cohesion = w;
  c.cohesion_range = lambda;
  QuietSimulation q(quiet_params(1.0e-6, c));
  const TemplateId t = q.sim.add_template(ClumpTemplate::sphere(r, kDensity));
  q.sim.add_clump(t, at(Vec3::Zero(), Vec3(-0.5 * v0, 0, 0)));
  q.sim.add_clump(t, at(Vec3(2.0 * r + 1.0e-9, 0, 0), Vec3(0.5 * v0, 0, 0)));
  q.sim.initialize();
  Separation out{0.0, 0.0};
  for (int k = 0; k < 2000; ++k) {
    q.sim.step();
    const ClumpStore& cl = q.sim.clumps();
    out.max_gap = std::max(out.max_gap, cl.position[1].x() - cl.position[0].x() - 2.0 * r);
  }
  out.final_speed = q.sim.clumps().velocity[1].x() - q.sim.clumps().velocity[0].x();
  return out;
}

TEST(Cohesion, NeckTakesItsWorkFromASeparatingPair) {
  const double r = 1.0e-4, w = 1.0e-3, lambda = 0.1;
  const double r_eff = 0.5 * r, mu = 0.5 * sphere_mass(r);
  const double work = std::numbers::pi * w * lambda * r_eff * r_eff;  // 7.9e-13 J
  const double v0 = std::sqrt(4.0 * work / mu);                       // leaves with v0 / sqrt(2)
  const Separation s = separate(w, lambda, v0);
  EXPECT_NEAR(s.final_speed, v0 / std::sqrt(2.0), 0.002 * v0);
  EXPECT_GT(s.max_gap, lambda * r_eff);
  // Without a range the pull acts only in contact: the pair leaves as it came.
  EXPECT_NEAR(separate(w, 0.0, v0).final_speed, v0, 1e-9 * v0);
}

TEST(Cohesion, NeckHoldsAPairWithLessThanItsWork) {
  const double r = 1.0e-4, w = 1.0e-3, lambda = 0.1;
  const double r_eff = 0.5 * r, mu = 0.5 * sphere_mass(r);
  const double work = std::numbers::pi * w * lambda * r_eff * r_eff;
  const double v0 = std::sqrt(work / mu);  // half the kinetic energy the neck takes
  const Separation s = separate(w, lambda, v0);
  EXPECT_LT(s.max_gap, lambda * r_eff);
  EXPECT_LT(std::abs(s.final_speed), 1e-3 * v0);
}

TEST(ContactModels, AutoPicksTheTermsWhoseCoefficientsAreSet) {
  ContactParams c;
  EXPECT_EQ(contact_model_for(c).name, "linear");
  c.rolling_friction = 0.1;
  EXPECT_EQ(contact_model_for(c).name, "linear_rolling");
  c.cohesion = 1e-4;
  EXPECT_EQ(contact_model_for(c).name, "linear_rolling_cohesion");
  c.rolling_friction = 0.0;
  EXPECT_EQ(contact_model_for(c).name, "linear_cohesion");
}

TEST(ContactModels, ANamedModelWithoutTheTermIsRefused) {
  SimulationParams p = quiet_params(1e-6, table3_contact());
  p.contact.rolling_friction = 0.1;
  p.contact_model = "linear";
  QuietSimulation q(p);
  q.sim.add_clump(q.sim.add_template(ClumpTemplate::sphere(1e-4, kDensity)), at(Vec3(0, 0, 1e-3)));
  try {
    q.sim.initialize();
    FAIL() << "accepted rolling friction with the plain linear model";
  } catch (const SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("contact.rolling_friction"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace regolith::test
