// Set-ups that must not run are refused by initialize() with a SetupError whose
// message names the cause. The time-step limit is that of a damped oscillator
// under central differences, 2/w (sqrt(1 + z^2) - z), for the normal spring on
// the element's mass and for the tangential spring on the mass the contact point
// moves (translation plus rotation): for a sphere 1/m + r^2 / (2/5 m r^2) = 3.5/m.
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <span>
#include <string>

namespace regolith::test {
namespace {

double oscillator_limit(double k, double c, double m) {
  const double w = std::sqrt(k / m);
  const double z = c / (2.0 * std::sqrt(k * m));
  return 2.0 / w * (std::sqrt(1.0 + z * z) - z);
}

// Builds two spheres 2.02 r apart (or as `place` says), then initializes; returns the SetupError message.
std::string setup_error(const SimulationParams& p, const std::function<void(Simulation&)>& place = {}) {
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  const double r = 1.0e-4;
  if (place) {
    place(sim);
  } else {
    const TemplateId t = sim.add_template(ClumpTemplate::sphere(r, kDensity));
    sim.add_clump(t, at(Vec3::Zero()));
    sim.add_clump(t, at(Vec3(2.02 * r, 0.0, 0.0)));
  }
  try {
    sim.initialize();
  } catch (const SetupError& e) {
    return e.what();
  }
  return "";
}

SimulationParams good_params() {
  SimulationParams p;
  p.contact = table3_contact();
  p.time_step = 1.0e-6;
  p.threads = 1;
  return p;
}

TEST(Validation, GoodSetupInitializes) { EXPECT_EQ(setup_error(good_params()), ""); }

TEST(Validation, NegativeOrZeroStiffnessNamesContactKn) {
  for (double kn : {-10.0, 0.0, std::nan("")}) {
    SimulationParams p = good_params();
    p.contact.kn = kn;
    const std::string msg = setup_error(p);
    EXPECT_NE(msg.find("contact.kn"), std::string::npos) << "kn = " << kn << ": '" << msg << "'";
  }
}

TEST(Validation, EachNegativeContactParameterIsNamed) {
  struct Case {
    const char* name;
    double ContactParams::*field;
  };
  for (const Case& c : {Case{"contact.kt", &ContactParams::kt}, Case{"contact.cn", &ContactParams::cn},
                        Case{"contact.ct", &ContactParams::ct}, Case{"contact.friction", &ContactParams::friction}}) {
    SimulationParams p = good_params();
    p.contact.*c.field = -1.0;
    const std::string msg = setup_error(p);
    EXPECT_NE(msg.find(c.name), std::string::npos) << c.name << ": '" << msg << "'";
  }
}

TEST(Validation, NonPositiveTimeStepAndUnknownModelAreNamed) {
  SimulationParams p = good_params();
  p.time_step = 0.0;
  EXPECT_NE(setup_error(p).find("time_step"), std::string::npos);
  p = good_params();
  p.contact_model = "hertz-mindlin-nonexistent";
  EXPECT_NE(setup_error(p).find("contact.model"), std::string::npos);
}

TEST(Validation, TimeStepAboveStabilityLimitIsRefused) {
  // Spheres of radius 1e-4 m with Table 3: the normal spring on m/2 (a pair of
  // equal spheres) limits, at ~4.7e-5 s.
  const double m = sphere_mass(1.0e-4);
  const ContactParams c = table3_contact();
  const double normal = oscillator_limit(c.kn, c.cn, 0.5 * m);
  const double tangential = oscillator_limit(c.kt, c.ct, 0.5 * m / 3.5);
  ASSERT_LT(normal, tangential);
  SimulationParams p = good_params();
  p.time_step = 1.05 * normal;
  const std::string msg = setup_error(p);
  EXPECT_NE(msg.find("stability"), std::string::npos) << msg;
  EXPECT_NE(msg.find("normal"), std::string::npos) << msg;
  p.time_step = 0.95 * normal;
  EXPECT_EQ(setup_error(p), "");
}

TEST(Validation, InitialOverlapBeyondToleranceIsRefused) {
  const double r = 1.0e-4;
  auto pair_at = [r](double distance) {
    return [r, distance](Simulation& sim) {
      const TemplateId t = sim.add_template(ClumpTemplate::sphere(r, kDensity));
      sim.add_clump(t, at(Vec3::Zero()));
      sim.add_clump(t, at(Vec3(distance, 0.0, 0.0)));
    };
  };
  // Default tolerance: 1% of the smaller radius.
  const std::string deep = setup_error(good_params(), pair_at(2.0 * r - 0.02 * r));
  EXPECT_NE(deep.find("overlap"), std::string::npos) << deep;
  EXPECT_EQ(setup_error(good_params(), pair_at(2.0 * r - 0.005 * r)), "");

  const std::string wall = setup_error(good_params(), [r](Simulation& sim) {
    sim.add_clump(sim.add_template(ClumpTemplate::sphere(r, kDensity)), at(Vec3(0.0, 0.0, 0.95 * r)));
    Wall floor;
    floor.name = "floor";
    sim.add_wall(floor);
  });
  EXPECT_NE(wall.find("overlap"), std::string::npos) << wall;
  EXPECT_NE(wall.find("floor"), std::string::npos) << wall;
}

// 0.03 mm grains (the paper's smallest) with Table 3: ct acting on a small
// sphere's rotation is stiffer than kn on its mass.
TEST(Validation, SmallGrainLimitIsSetByTangentialDashpotOnRotation) {
  const double r = 1.5e-5;
  const double m = sphere_mass(r);
  const ContactParams c = table3_contact();
  const double m_t = 0.5 * m / 3.5;  // pair of equal spheres, translation plus rotation
  const double w = std::sqrt(c.kt / m_t);
  const double z = c.ct / (2.0 * std::sqrt(c.kt * m_t));
  const double hand = 2.0 / w * (std::sqrt(1.0 + z * z) - z);
  const double normal_only = oscillator_limit(c.kn, c.cn, 0.5 * m);

  const ClumpTemplate grain = ClumpTemplate::sphere(r, kDensity);
  const StabilityLimit limit = time_step_limit(std::span<const ClumpTemplate>(&grain, 1), c);
  std::printf("0.03 mm grain: limit %.6e s (hand %.6e s), translational normal limit %.6e s\n", limit.time_step, hand,
              normal_only);
  EXPECT_LT(relative_error(limit.time_step, hand), 1e-12);
  EXPECT_LT(limit.time_step, normal_only);
  EXPECT_NE(limit.reason.find("tangential"), std::string::npos) << limit.reason;

  auto grains = [r](Simulation& sim) {
    const TemplateId t = sim.add_template(ClumpTemplate::sphere(r, kDensity));
    sim.add_clump(t, at(Vec3::Zero()));
    sim.add_clump(t, at(Vec3(2.1 * r, 0.0, 0.0)));
  };
  // The paper's 1e-6 s runs, above half the limit: accepted with a warning.
  SimulationParams p = good_params();
  {
    QuietSimulation q(p);
    grains(q.sim);
    EXPECT_NO_THROW(q.sim.initialize());
    ASSERT_EQ(q.warnings.size(), 1u);
    EXPECT_NE(q.warnings[0].find("stability"), std::string::npos) << q.warnings[0];
  }
  // A step the normal law alone would allow is refused because of the rotation.
  p.time_step = std::sqrt(hand * normal_only);
  const std::string msg = setup_error(p, grains);
  EXPECT_NE(msg.find("stability"), std::string::npos) << msg;
  EXPECT_NE(msg.find("tangential"), std::string::npos) << msg;
}

// The hand formula is the real stability boundary of the integrator for the
// rotational mode: a 0.03 mm sphere rolling on a floor (contact-point mass m/3.5)
// settles at 0.95 of 2/w (sqrt(1 + z^2) - z) and grows at 1.05 of it, below the
// normal limit. (The step check is bypassed for the experiment.)
TEST(Validation, TangentialLimitIsTheIntegratorsStabilityBoundary) {
  const double r = 1.5e-5;
  const double m = sphere_mass(r);
  ContactParams c = table3_contact();
  c.friction = 1.0e3;  // no sliding cap, so an instability cannot hide behind Coulomb's limit
  const double limit = oscillator_limit(c.kt, c.ct, m / 3.5);
  ASSERT_LT(1.05 * limit, oscillator_limit(c.kn, c.cn, m));
  const double v0 = 1.0e-4;
  auto max_speed = [&](double dt) {
    SimulationParams p = quiet_params(dt, c);
    p.gravity = Vec3(0.0, 0.0, -9.81);
    p.max_time_step_fraction = 10.0;
    QuietSimulation q(p);
    q.sim.add_clump(q.sim.add_template(ClumpTemplate::sphere(r, kDensity)),
                    at(Vec3(0.0, 0.0, r - m * 9.81 / c.kn), Vec3(v0, 0.0, 0.0)));
    Wall floor;
    floor.name = "floor";
    q.sim.add_wall(floor);
    q.sim.initialize();
    double fastest = 0.0;
    for (int k = 0; k < 3000; ++k) {
      q.sim.step();
      fastest = std::max(fastest, q.sim.clumps().velocity[0].norm());
    }
    return fastest;
  };
  const double below = max_speed(0.95 * limit);
  const double above = max_speed(1.05 * limit);
  std::printf("rolling 0.03 mm sphere: max speed %.3e m/s at 0.95 limit, %.3e m/s at 1.05 limit (v0 %.1e)\n", below,
              above, v0);
  EXPECT_LT(below, 1.01 * v0);
  EXPECT_GT(above, 3.0 * v0);
}

}  // namespace
}  // namespace regolith::test
