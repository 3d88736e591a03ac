// Energy bookkeeping. Undamped, frictionless contacts are conservative: once
// all bodies are apart again the kinetic energy must equal the initial one
// (velocity Verlet errs by O(dt^2) only while a contact is active). Damped
// contacts under gravity must bring a heap to rest.
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace regolith::test {
namespace {

// Uniform in [lo, hi) from the raw 32-bit output: the same numbers on every standard library.
bool all_apart(const Simulation& sim) {
  for (const Vec3& f : sim.clumps().force)
    if (f.squaredNorm() > 0.0) return false;
  return true;
}

TEST(Energy, UndampedFrictionlessCollisionsConserveKineticEnergy) {
  const double r = 1.0e-4;
  const double box = 6.0 * r;
  ContactParams c;
  c.kn = 10.0;
  c.kt = 2.5;
  c.cn = 0.0;
  c.ct = 0.0;
  c.friction = 0.0;
  // Shortest contact: two of the smallest spheres, pi / sqrt(kn / (m/2)); >= 200 steps per contact.
  const double m_small = sphere_mass(0.8 * r);
  const double dt = std::numbers::pi / std::sqrt(c.kn / (0.5 * m_small)) / 200.0;
  QuietSimulation q(quiet_params(dt, c));
  Simulation& sim = q.sim;
  sim.set_periodic(0, 0.0, box);
  sim.set_periodic(1, 0.0, box);
  sim.add_wall(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ()));
  sim.add_wall(plane_wall("lid", Vec3(0.0, 0.0, box), -Vec3::UnitZ()));
  std::mt19937 gen(12345);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) {
        const double radius = uniform(gen, 0.8 * r, r);
        const Vec3 v(uniform(gen, -0.1, 0.1), uniform(gen, -0.1, 0.1), uniform(gen, -0.1, 0.1));
        sim.add_clump(sim.add_template(ClumpTemplate::sphere(radius, kDensity)),
                      at(Vec3(1.5 + 3.0 * i, 1.5 + 3.0 * j, 1.5 + 3.0 * k) * r, v));
      }
  sim.initialize();
  const double e0 = sim.kinetic_energy();
  Vec3 p0 = Vec3::Zero();
  double p_scale = 0.0;
  for (std::size_t cl = 0; cl < sim.clumps().size(); ++cl) {
    p0 += sim.clumps().mass[cl] * sim.clumps().velocity[cl];
    p_scale += sim.clumps().mass[cl] * sim.clumps().velocity[cl].norm();
  }

  std::vector<bool> was_touching(sim.clumps().size(), false);
  int contact_starts = 0;
  double worst = 0.0;
  int checks = 0;
  auto advance = [&] {
    sim.step();
    for (std::size_t cl = 0; cl < sim.clumps().size(); ++cl) {
      const bool touching = sim.clumps().force[cl].squaredNorm() > 0.0;
      contact_starts += touching && !was_touching[cl];
      was_touching[cl] = touching;
    }
  };
  for (int block = 0; block < 8; ++block) {
    for (int k = 0; k < 5000; ++k) advance();
    int extra = 0;
    while (!all_apart(sim) && extra++ < 20000) advance();
    ASSERT_TRUE(all_apart(sim));
    const double err = std::abs(sim.kinetic_energy() - e0) / e0;
    worst = std::max(worst, err);
    ++checks;
    EXPECT_LT(err, 1e-4) << "after " << sim.steps_done() << " steps";
    Vec3 p = Vec3::Zero();
    for (std::size_t cl = 0; cl < sim.clumps().size(); ++cl) p += sim.clumps().mass[cl] * sim.clumps().velocity[cl];
    // The walls take z momentum; x and y are periodic and must be conserved.
    EXPECT_LT(std::abs(p.x() - p0.x()) + std::abs(p.y() - p0.y()), 1e-12 * p_scale);
  }
  std::printf("%d contact starts, %d checks, worst |dKE|/KE = %.2e (%.0f steps per shortest contact)\n", contact_starts,
              checks, worst, 200.0);
  EXPECT_GE(contact_starts, 30) << "too few collisions for a meaningful test";
}

TEST(Energy, DampedHeapUnderGravityComesToRest) {
  SimulationParams p = quiet_params(1.0e-6, table3_contact());
  p.gravity = Vec3(0.0, 0.0, -9.81);
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  const double r_min = 3.0e-5;
  const double r_max = 5.0e-5;
  // Body-centred layers: each sphere of an odd layer sits over the pocket of
  // four spheres below, so the heap is nearly packed from the start.
  const double a = 2.0 * r_max + 4.0e-6;             // horizontal spacing: no initial overlaps
  const double dz = std::sqrt(a * a - 0.5 * a * a);  // layer spacing: centre distance a to the pocket
  const int side = 4;
  const int layers = 6;
  const double width = side * a;
  sim.add_wall(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ()));
  sim.add_wall(plane_wall("x-", Vec3::Zero(), Vec3::UnitX()));
  sim.add_wall(plane_wall("x+", Vec3(width, 0.0, 0.0), -Vec3::UnitX()));
  sim.add_wall(plane_wall("y-", Vec3::Zero(), Vec3::UnitY()));
  sim.add_wall(plane_wall("y+", Vec3(0.0, width, 0.0), -Vec3::UnitY()));
  std::mt19937 gen(2024);
  double mass_sum = 0.0;
  double radius_sum = 0.0;
  for (int k = 0; k < layers; ++k) {
    const int per_side = k % 2 == 0 ? side : side - 1;
    const double shift = k % 2 == 0 ? 0.5 * a : a;
    for (int j = 0; j < per_side; ++j)
      for (int i = 0; i < per_side; ++i) {
        const double radius = uniform(gen, r_min, r_max);
        const Vec3 x(shift + i * a + uniform(gen, -1.5e-6, 1.5e-6), shift + j * a + uniform(gen, -1.5e-6, 1.5e-6),
                     r_max + k * dz + 1.0e-6);
        sim.add_clump(sim.add_template(ClumpTemplate::sphere(radius, kDensity)), at(x));
        mass_sum += sphere_mass(radius);
        radius_sum += radius;
      }
  }
  sim.initialize();
  const double n = static_cast<double>(sim.clumps().size());
  const double m = mass_sum / n;
  const double d = 2.0 * radius_sum / n;
  const double mgd = m * 9.81 * d;  // lifting one mean grain by one mean diameter

  // At rest: the whole heap holds less kinetic energy than 1e-3 of the work to
  // lift one mean grain by one mean diameter, through 10 ms in a row, within
  // 120 ms. (A grain rolling without slip on the floor is undamped in this
  // contact law, so the energy need not fall to zero.) When it gets there is
  // chaotic: a change in the last bit of any force moves it by several ms.
  const double at_rest = 1e-3 * mgd;
  double peak = 0.0;
  double late_max = std::numeric_limits<double>::infinity();
  int quiet_blocks = 0;
  for (int block = 0; block < 120 && quiet_blocks < 10; ++block) {
    sim.step(1000);
    const double ke = sim.kinetic_energy();
    peak = std::max(peak, ke);
    quiet_blocks = ke < at_rest ? quiet_blocks + 1 : 0;
    late_max = quiet_blocks == 1 ? ke : std::max(late_max, ke);
    if (block % 10 == 9)
      std::printf("t = %5.3f s: KE = %.3e J = %.2e m g d, touching pairs %zu\n", sim.time(), ke, ke / mgd,
                  sim.touching_pairs());
  }
  EXPECT_GT(peak, 1.0 * mgd) << "the heap never moved";
  EXPECT_GT(sim.touching_pairs(), sim.clumps().size()) << "the grains should rest on each other";
  EXPECT_EQ(quiet_blocks, 10) << "the heap did not come to rest within 120 ms";
  EXPECT_LT(late_max, at_rest);
  double max_speed = 0.0;
  double max_z = 0.0;
  for (std::size_t cl = 0; cl < sim.clumps().size(); ++cl) {
    max_speed = std::max(max_speed, sim.clumps().velocity[cl].norm());
    max_z = std::max(max_z, sim.clumps().position[cl].z());
  }
  EXPECT_LT(max_z, r_max + layers * dz) << "a grain rose above the initial heap";
  std::printf("peak KE %.3e m g d, at rest from t = %.3f s (max %.3e m g d over the last 10 ms), max speed %.2e m/s\n",
              peak / mgd, sim.time() - 0.010, late_max / mgd, max_speed);
}

}  // namespace
}  // namespace regolith::test
