// Torque-free rotation of a rigid asymmetric clump (no gravity, no walls, no
// contacts). Euler's equations conserve the world-frame angular momentum L and
// the kinetic energy; spin about the axis of the largest or smallest principal
// moment is stable, spin about the intermediate axis is not: a perturbation
// grows as exp(lambda t), lambda = Omega sqrt((I2 - I1)(I3 - I2) / (I1 I3)).
#include "engine/integrator.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

namespace regolith::test {
namespace {

// Four non-overlapping spheres of different radii: exact mass properties, three distinct moments.
ClumpTemplate asymmetric_clump() {
  const std::array<Vec3, 4> centres{Vec3(0.0, 0.0, 0.0), Vec3(2.3e-4, 0.0, 0.0), Vec3(0.0, 2.0e-4, 0.0),
                                    Vec3(0.5e-4, 0.5e-4, 1.8e-4)};
  const std::array<double, 4> radii{1.0e-4, 0.8e-4, 0.6e-4, 0.5e-4};
  return ClumpTemplate::from_spheres(centres, radii, kDensity);
}

const Quat kTilted = Quat(Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized()));
constexpr double kOmega = 5000.0;  // rad/s
constexpr double kDt = 1.0e-6;     // |omega| dt = 5e-3

struct FreeBody {
  QuietSimulation q;
  explicit FreeBody(const Vec3& omega_body) : q(quiet_params(kDt, table3_contact())) {
    ClumpInit init = at(Vec3::Zero(), Vec3::Zero(), kTilted * omega_body);
    init.orientation = kTilted;
    q.sim.add_clump(q.sim.add_template(asymmetric_clump()), init);
    q.sim.initialize();
  }
  Simulation& sim() { return q.sim; }
  Vec3 body_omega() { return sim().clumps().orientation[0].conjugate() * sim().clumps().angular_velocity[0]; }
  Vec3 world_axis(int k) { return sim().clumps().orientation[0] * Vec3::Unit(k); }
};

Vec3 spin_about(int axis, double perturbation) {
  Vec3 w = Vec3::Constant(perturbation * kOmega);
  w[axis] = kOmega;
  return w;
}

TEST(Rotation, ClumpHasThreeDistinctAscendingPrincipalMoments) {
  const Vec3 i = asymmetric_clump().inertia;
  EXPECT_GT(i[1], 1.05 * i[0]);
  EXPECT_GT(i[2], 1.05 * i[1]);
}

TEST(Rotation, FreeAsymmetricClumpConservesAngularMomentumAndEnergy) {
  // A generic spin, not near any principal axis, so all terms of Euler's equations act.
  FreeBody b(Vec3(0.6, -0.5, 0.62) * kOmega);
  Simulation& sim = b.sim();
  const Vec3 l0 = sim.angular_momentum(0);
  const double e0 = sim.rotational_kinetic_energy(0);
  double worst_l = 0.0;
  double worst_e = 0.0;
  double body_change = 0.0;  // the body-frame spin must actually evolve
  const Vec3 w0 = b.body_omega();
  for (int block = 0; block < 100; ++block) {
    sim.step(1000);
    worst_l = std::max(worst_l, (sim.angular_momentum(0) - l0).norm() / l0.norm());
    worst_e = std::max(worst_e, std::abs(sim.rotational_kinetic_energy(0) - e0) / e0);
    body_change = std::max(body_change, (b.body_omega() - w0).norm() / w0.norm());
  }
  std::printf("1e5 steps: max |dL|/|L| = %.2e, max |dE|/E = %.2e\n", worst_l, worst_e);
  EXPECT_LT(worst_l, 1e-6);
  EXPECT_LT(worst_e, 1e-6);
  EXPECT_GT(body_change, 0.1) << "the body-frame angular velocity should change under Euler's equations";
  EXPECT_EQ(sim.clumps().velocity[0], Vec3::Zero());
  EXPECT_EQ(sim.clumps().position[0], Vec3::Zero());
}

TEST(Rotation, SpinAboutIntermediateAxisFlips) {
  FreeBody b(spin_about(1, 1e-3));
  double min_component = kOmega;
  for (int k = 0; k < 100000; ++k) {
    b.sim().step();
    min_component = std::min(min_component, b.body_omega()[1]);
  }
  std::printf("intermediate axis: min omega_2 / Omega = %.3f\n", min_component / kOmega);
  EXPECT_LT(min_component, -0.5 * kOmega) << "the intermediate axis should flip over";
}

TEST(Rotation, IntermediateAxisPerturbationGrowsAtEulerRate) {
  const Vec3 i = asymmetric_clump().inertia;
  const double lambda = kOmega * std::sqrt((i[1] - i[0]) * (i[2] - i[1]) / (i[0] * i[2]));
  const double eps = 1e-6;
  FreeBody b(spin_about(1, eps));
  double t10 = -1.0;
  double t100 = -1.0;
  for (int k = 0; k < 100000 && t100 < 0.0; ++k) {
    b.sim().step();
    const Vec3 w = b.body_omega();
    const double amp = std::hypot(w[0], w[2]) / (std::sqrt(2.0) * eps * kOmega);
    if (t10 < 0.0 && amp > 10.0) t10 = b.sim().time();
    if (t100 < 0.0 && amp > 100.0) t100 = b.sim().time();
  }
  ASSERT_GT(t10, 0.0);
  ASSERT_GT(t100, 0.0);
  const double measured = std::log(10.0) / (t100 - t10);
  std::printf("growth rate %.2f 1/s, linearised Euler %.2f 1/s\n", measured, lambda);
  EXPECT_LT(relative_error(measured, lambda), 0.02);
}

void expect_stable_spin(int axis) {
  FreeBody b(spin_about(axis, 1e-3));
  double worst_angle = 0.0;
  double min_component = kOmega;
  for (int k = 0; k < 100000; ++k) {
    b.sim().step();
    if (k % 10 != 0) continue;
    const Vec3 l = b.sim().angular_momentum(0).normalized();
    worst_angle = std::max(worst_angle, std::acos(std::min(1.0, std::abs(l.dot(b.world_axis(axis))))));
    min_component = std::min(min_component, b.body_omega()[axis]);
  }
  const double degrees = worst_angle * 180.0 / std::numbers::pi;
  std::printf("axis %d: max angle(axis, L) = %.3f deg\n", axis, degrees);
  EXPECT_LT(degrees, 2.0);
  EXPECT_GT(min_component, 0.99 * kOmega);
}

TEST(Rotation, SpinAboutSmallestMomentAxisIsStable) { expect_stable_spin(0); }
TEST(Rotation, SpinAboutLargestMomentAxisIsStable) { expect_stable_spin(2); }

}  // namespace
}  // namespace regolith::test

namespace regolith::test {
namespace {

// kick_drift_place solves the free rotations of groups of clumps side by side;
// each clump must still get exactly what kick_drift_place_clump gives it alone,
// whatever its place in a group, and whatever mix of fixed clumps, spheres and
// bodies at rest (zero angular momentum) shares its group.
TEST(Rotation, ClumpsRotatedSideBySideMatchOneAtATimeBitwise) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto random_vector = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  ClumpStore clumps;
  ElementStore elements;
  for (std::size_t c = 0; c < 23; ++c) {
    const bool sphere = c % 7 == 3;
    clumps.position.push_back(random_vector() * 1e-3);
    clumps.orientation.push_back(Quat(Eigen::AngleAxisd(3.0 * u(rng), random_vector().normalized())));
    clumps.velocity.push_back(random_vector() * 0.1);
    clumps.angular_velocity.push_back(c % 5 == 4 ? Vec3::Zero() : Vec3(random_vector() * 3000.0));
    clumps.mass.push_back(1e-9 * (2.0 + u(rng)));
    clumps.inertia.push_back(sphere ? Vec3::Constant(2e-18) : Vec3(1e-18, 2e-18 + 1e-19 * u(rng), 3e-18));
    clumps.inverse_inertia.push_back(clumps.inertia.back().cwiseInverse());
    clumps.force.push_back(random_vector() * 1e-8);
    clumps.torque.push_back(c % 5 == 4 ? Vec3::Zero() : Vec3(random_vector() * 1e-12));
    clumps.fixed.push_back(c % 6 == 5 ? 1 : 0);
    clumps.shape.push_back(0);
    clumps.first_element.push_back(static_cast<ElementId>(elements.position.size()));
    clumps.element_count.push_back(sphere ? 1 : 3);
    clumps.image.push_back(Image::Zero());
    for (std::uint32_t k = 0; k < clumps.element_count.back(); ++k) {
      elements.position.push_back(Vec3::Zero());
      elements.radius.push_back(1e-5);
      elements.owner.push_back(static_cast<ClumpId>(c));
      elements.body_offset.push_back(sphere ? Vec3(Vec3::Zero()) : Vec3(random_vector() * 2e-5));
      elements.force.push_back(Vec3::Zero());
      elements.torque.push_back(Vec3::Zero());
    }
  }
  // Records kept, as in a bed of spheres: the free spheres take a loop of their own
  // (kick_drift_place_sphere), which must write what the general path writes.
  elements.record.resize(elements.size());
  const std::vector<Vec3> reference(elements.position.size(), Vec3(1e-4, 0.0, 0.0));
  const std::vector<double> margin(clumps.size(), 1e-6);
  const Vec3 gravity(0.0, 0.0, -9.81);
  ClumpStore one_clumps = clumps;
  ElementStore one_elements = elements;
  double moved2 = 0.0;
  for (std::size_t c = 0; c < clumps.size(); ++c)
    moved2 = std::max(moved2, kick_drift_place_clump(one_clumps, c, one_elements, gravity, 0.5 * kDt, kDt, reference));
  for (int threads : {1, 2}) {
    ClumpStore grouped_clumps = clumps;
    ElementStore grouped_elements = elements;
    const ListStaleness stale = kick_drift_place(Executor(threads), grouped_clumps, grouped_elements, gravity,
                                                 0.5 * kDt, kDt, reference, margin);
    EXPECT_EQ(stale.wall, std::sqrt(moved2) - 2e-6);
    for (std::size_t c = 0; c < clumps.size(); ++c) {
      EXPECT_EQ(grouped_clumps.orientation[c].coeffs(), one_clumps.orientation[c].coeffs()) << "clump " << c;
      EXPECT_EQ(grouped_clumps.angular_velocity[c], one_clumps.angular_velocity[c]) << "clump " << c;
      EXPECT_EQ(grouped_clumps.velocity[c], one_clumps.velocity[c]) << "clump " << c;
      EXPECT_EQ(grouped_clumps.position[c], one_clumps.position[c]) << "clump " << c;
    }
    EXPECT_EQ(grouped_elements.position, one_elements.position);
    for (std::size_t e = 0; e < elements.size(); ++e) {
      const ElementRecord& a = grouped_elements.record[e];
      const ElementRecord& b = one_elements.record[e];
      const std::array<double, 13> x{a.x, a.y, a.z, a.radius, a.vx, a.vy, a.vz, a.wx, a.wy, a.wz, a.ax, a.ay, a.az};
      const std::array<double, 13> y{b.x, b.y, b.z, b.radius, b.vx, b.vy, b.vz, b.wx, b.wy, b.wz, b.ax, b.ay, b.az};
      EXPECT_EQ(x, y) << "element " << e;
    }
    // Not trivially equal: the clumps did rotate.
    EXPECT_NE(grouped_clumps.orientation[0].coeffs(), clumps.orientation[0].coeffs());
  }
}

// A sphere's Cayley step applied from the left to its world-frame angular
// velocity is the body-frame step of the same rotation: q (1, R^T w h) = (1, w h) q.
TEST(Rotation, WorldFrameCayleyStepIsTheBodyFrameStep) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    const Quat q = Quat(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Vec3 omega = 3000.0 * Vec3(u(rng), u(rng), u(rng));  // rad/s, |w| dt up to 5e-3
    const Quat world = cayley_step_world(q, omega, kDt);
    const Quat body = cayley_step(q, q.conjugate() * omega, kDt);
    EXPECT_NEAR(world.norm(), 1.0, 1e-15) << "case " << k;
    EXPECT_LT((world.coeffs() - body.coeffs()).norm(), 4e-15) << "case " << k;
    // And it turns by 2 atan(|w| dt / 2) about w.
    const double angle = q.angularDistance(world);
    EXPECT_NEAR(angle, 2.0 * std::atan(0.5 * omega.norm() * kDt), 1e-12) << "case " << k;
  }
}

}  // namespace
}  // namespace regolith::test

namespace regolith::test {
namespace {

// A sphere centred on its clump keeps the orientation it was given
// (centred_sphere in engine/integrator.hpp): the step does not integrate it,
// because nothing reads it. Shown here: spinning spheres that meet obliquely
// and roll on a floor under gravity follow bitwise the same paths whatever
// orientations they start in, and each keeps its own.
TEST(Rotation, CentredSpheresMoveTheSameWhateverTheirOrientation) {
  const auto run = [](bool tilted) {
    SimulationParams p = quiet_params(kDt, table3_contact());
    p.gravity = Vec3(0.0, 0.0, -9.81);
    auto q = std::make_unique<QuietSimulation>(p);
    Simulation& sim = q->sim;
    const double r = 4e-5;
    const TemplateId t = sim.add_template(ClumpTemplate::sphere(r, kDensity));
    sim.add_wall(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ()));
    const std::array<ClumpInit, 3> starts{
        at(Vec3(0.0, 0.0, 1.001 * r), Vec3(0.02, 0.0, 0.0), Vec3(0.0, 900.0, 0.0)),
        at(Vec3(2.6 * r, 0.4 * r, 1.3 * r), Vec3(-0.02, 0.0, -0.01), Vec3(300.0, -200.0, 500.0)),
        at(Vec3(-2.4 * r, -0.3 * r, 1.002 * r), Vec3(0.01, 0.005, 0.0))};
    for (std::size_t k = 0; k < starts.size(); ++k) {
      ClumpInit init = starts[k];
      if (tilted) init.orientation = Quat(Eigen::AngleAxisd(0.5 + k, Vec3(1.0, -2.0, 0.7 + k).normalized()));
      sim.add_clump(t, init);
    }
    sim.initialize();
    sim.step(20000);
    return q;
  };
  const auto plain = run(false);
  const auto tilted = run(true);
  const ClumpStore& a = plain->sim.clumps();
  const ClumpStore& b = tilted->sim.clumps();
  ASSERT_GT(plain->sim.rebuilds(), 0u);
  for (std::size_t c = 0; c < a.size(); ++c) {
    EXPECT_EQ(a.position[c], b.position[c]) << "clump " << c;
    EXPECT_EQ(a.velocity[c], b.velocity[c]) << "clump " << c;
    EXPECT_EQ(a.angular_velocity[c], b.angular_velocity[c]) << "clump " << c;
    EXPECT_GT(a.angular_velocity[c].norm(), 1.0) << "clump " << c << " should be turning";
    EXPECT_EQ(a.orientation[c].coeffs(), Quat::Identity().coeffs()) << "clump " << c;
    const Quat given(Eigen::AngleAxisd(0.5 + c, Vec3(1.0, -2.0, 0.7 + c).normalized()));
    EXPECT_EQ(b.orientation[c].coeffs(), given.normalized().coeffs()) << "clump " << c;
  }
  EXPECT_EQ(plain->sim.elements().force, tilted->sim.elements().force);
  EXPECT_EQ(plain->sim.elements().torque, tilted->sim.elements().torque);
}

}  // namespace
}  // namespace regolith::test
