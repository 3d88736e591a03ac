// Two asymmetric clumps colliding off centre, in free space: the contact forces
// are internal, equal and opposite, and act at one contact point, so the total
// momentum and the total angular momentum about any point are conserved, while
// the clumps' own spins and velocities change. A torque taken about the wrong
// point (an element's centre instead of its clump's centre of mass, say) breaks
// the conservation of angular momentum, not that of momentum.
#include "support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace regolith::test {
namespace {

struct Totals {
  Vec3 momentum = Vec3::Zero();
  Vec3 angular_momentum = Vec3::Zero();  // about the origin
};

Totals totals(const Simulation& sim) {
  Totals t;
  const ClumpStore& c = sim.clumps();
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Vec3 p = c.mass[k] * c.velocity[k];
    t.momentum += p;
    t.angular_momentum += c.position[k].cross(p) + sim.angular_momentum(static_cast<ClumpId>(k));
  }
  return t;
}

TEST(ClumpCollision, OffCentreCollisionConservesMomentumAndAngularMomentum) {
  constexpr double r = 50e-6;
  constexpr double dt = 1e-7;
  QuietSimulation q(quiet_params(dt, table3_contact()));
  Simulation& sim = q.sim;
  const TemplateId t = sim.add_template(four_sphere_clump(r));
  ClumpInit a = at(Vec3::Zero(), Vec3(0.05, 0.0, 0.0), Vec3(2000.0, -1000.0, 500.0));
  a.orientation = Quat(Eigen::AngleAxisd(0.4, Vec3(1.0, 0.3, -0.2).normalized()));
  ClumpInit b = at(Vec3(3.3 * r, 0.9 * r, -0.4 * r), Vec3(-0.05, 0.01, 0.0), Vec3(-800.0, 1500.0, 300.0));
  b.orientation = Quat(Eigen::AngleAxisd(2.1, Vec3(-0.4, 1.0, 0.5).normalized()));
  sim.add_clump(t, a);
  sim.add_clump(t, b);
  sim.initialize();
  ASSERT_TRUE(q.warnings.empty()) << q.warnings.front();

  const Totals before = totals(sim);
  const Vec3 spin_before = sim.angular_momentum(0);
  double worst_p = 0.0;
  double worst_l = 0.0;
  std::size_t steps_touching = 0;
  for (int k = 0; k < 40000; ++k) {
    sim.step();
    const Totals now = totals(sim);
    worst_p = std::max(worst_p, (now.momentum - before.momentum).norm() / before.momentum.norm());
    worst_l =
        std::max(worst_l, (now.angular_momentum - before.angular_momentum).norm() / before.angular_momentum.norm());
    if (sim.clumps().force[0].norm() > 0.0) ++steps_touching;
  }
  const double spin_change = (sim.angular_momentum(0) - spin_before).norm() / spin_before.norm();
  std::printf("%zu steps touching; max |dP|/|P| = %.2e, max |dL|/|L| = %.2e; clump 0's spin changed by %.2f\n",
              steps_touching, worst_p, worst_l, spin_change);
  ASSERT_GT(steps_touching, 50u) << "the clumps should collide";
  EXPECT_GT(spin_change, 0.05) << "the collision should change the clumps' spins";
  EXPECT_LT(worst_p, 1e-12);
  EXPECT_LT(worst_l, 1e-9);
}

}  // namespace
}  // namespace regolith::test
