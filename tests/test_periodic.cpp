// Periodic boundaries. A pair that touches across the boundary must feel the
// same force, normal and tangential, as the same pair inside the box, even while
// one sphere's centre crosses the boundary mid-contact. A box thinner than the
// cut-off lets a pair touch directly and through an image at once: those are
// two contacts, each with its own tangential history.
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace regolith::test {
namespace {

ContactParams frictional_contact() {
  ContactParams c;
  c.kn = 10.0;
  c.kt = 2.5;
  c.cn = 1.0e-5;
  c.ct = 0.5e-5;
  c.friction = 0.5;
  return c;
}

struct PairRun {
  std::vector<Vec3> force;  // on element 0 from element 1, every step
  std::vector<Vec3> velocity0, velocity1;
  std::uint64_t rebuilds = 0;
  int crossed_during_contact = 0;  // steps in contact at which sphere 0's centre crossed x = L
};

// Spheres 0 and 1 collide along x with a relative tangential (y) velocity while
// both drift at 0.5 m/s along +x; sphere 0 starts at x0.
PairRun drifting_collision(double x0) {
  const double r0 = 1.0e-4;
  const double r1 = 0.8e-4;
  const double length = 1.0e-3;
  SimulationParams p = quiet_params(1.0e-7, frictional_contact());
  p.skin = 2.0e-6;  // rebuild every ~20 steps
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  sim.set_periodic(0, 0.0, length);
  const double x1 = x0 + r0 + r1 - 1.0e-9;
  sim.add_clump(sim.add_template(ClumpTemplate::sphere(r0, kDensity)),
                at(Vec3(x0, 3.0e-4, 0.0), Vec3(0.505, 0.004, 0.0), Vec3(0.0, 0.0, 30.0)));
  sim.add_clump(sim.add_template(ClumpTemplate::sphere(r1, kDensity)),
                at(Vec3(x1 >= length ? x1 - length : x1, 3.0e-4, 0.0), Vec3(0.495, -0.004, 0.0)));
  sim.initialize();
  PairRun run;
  bool beyond = sim.clumps().position[0].x() >= length;
  for (int k = 0; k < 1200; ++k) {
    sim.step();
    const Vec3 f = pair_force_on_first(sim, 0, 1);
    run.force.push_back(f);
    run.velocity0.push_back(sim.clumps().velocity[0]);
    run.velocity1.push_back(sim.clumps().velocity[1]);
    // Stored positions are not wrapped: the search bins them into the box.
    const bool now_beyond = sim.clumps().position[0].x() >= length;
    if (now_beyond != beyond && f.squaredNorm() > 0.0) ++run.crossed_during_contact;
    beyond = now_beyond;
  }
  run.rebuilds = sim.rebuilds();
  return run;
}

TEST(Periodic, PairAcrossBoundaryFeelsSameForceAsPairInsideBox) {
  // Sphere 0's centre crosses x = L about 30 steps into the ~750-step contact.
  const PairRun across = drifting_collision(1.0e-3 - 1.5e-6);
  const PairRun inside = drifting_collision(0.5e-3 - 1.5e-6);
  ASSERT_EQ(across.force.size(), inside.force.size());
  double peak = 0.0;
  double peak_tangential = 0.0;
  int touching = 0;
  for (const Vec3& f : inside.force) {
    peak = std::max(peak, f.norm());
    peak_tangential = std::max(peak_tangential, std::hypot(f.y(), f.z()));
    touching += f.squaredNorm() > 0.0;
  }
  ASSERT_GT(touching, 500) << "the pair should be in contact for most of the run";
  ASSERT_GT(peak_tangential, 0.05 * peak) << "the tangential force should be a sizeable part of the test";
  EXPECT_EQ(across.crossed_during_contact, 1) << "sphere 0 should cross the boundary mid-contact";
  EXPECT_GT(across.rebuilds, 20u);
  double worst = 0.0;
  double worst_tangential = 0.0;
  double worst_velocity = 0.0;
  for (std::size_t k = 0; k < inside.force.size(); ++k) {
    const Vec3 d = across.force[k] - inside.force[k];
    worst = std::max(worst, d.norm() / peak);
    worst_tangential = std::max(worst_tangential, std::hypot(d.y(), d.z()) / peak_tangential);
    worst_velocity = std::max(worst_velocity, (across.velocity0[k] - inside.velocity0[k]).norm() / 0.5);
    worst_velocity = std::max(worst_velocity, (across.velocity1[k] - inside.velocity1[k]).norm() / 0.5);
  }
  std::printf("across vs inside: max |dF|/F_peak = %.2e, tangential %.2e, velocities %.2e\n", worst, worst_tangential,
              worst_velocity);
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(worst_tangential, 1e-10);
  EXPECT_LT(worst_velocity, 1e-12);
}

// --- double image: L = 3.8 R along y, the spheres 1.9 R apart touch both ways ---

struct DoubleImage {
  static constexpr double r = 1.0e-4;
  static constexpr double length = 3.8 * r;
  static constexpr double vt = 0.01;  // relative tangential speed along x
  QuietSimulation q;
  // Sphere 1 slides along x at v1 relative to sphere 0, which spins at w0; both drift at `drift`.
  explicit DoubleImage(const Vec3& v1 = Vec3(vt, 0.0, 0.0), const Vec3& w0 = Vec3::Zero(),
                       const Vec3& drift = Vec3::Zero())
      : q(params()) {
    q.sim.set_periodic(1, 0.0, length);
    const TemplateId t = q.sim.add_template(ClumpTemplate::sphere(r, kDensity));
    q.sim.add_clump(t, at(Vec3(0.0, 0.5 * r, 0.0), drift, w0));
    q.sim.add_clump(t, at(Vec3(0.0, 2.4 * r, 0.0), drift + v1));
    q.sim.initialize();
  }
  static SimulationParams params() {
    SimulationParams p = quiet_params(1.0e-6, frictional_contact());
    p.max_initial_overlap = 0.2;  // both contacts start 0.1 R deep
    p.skin = 1.0e-9;              // rebuild, and carry both histories over, every few steps of sliding
    return p;
  }
};

TEST(Periodic, PairTouchingDirectlyAndThroughImageHoldsTwoContacts) {
  DoubleImage d;
  const Simulation& sim = d.q.sim;
  const std::vector<std::size_t> pair = contacts_between(sim, 0, 1);
  ASSERT_EQ(pair.size(), 2u);
  // The same two elements: the images differ by their shifts (and so their keys).
  EXPECT_NE(sim.contacts().image_shift[pair[0]], sim.contacts().image_shift[pair[1]]);
  EXPECT_EQ(sim.touching_pairs(), 2u);
  for (std::size_t p : pair) {
    // The image offset brings element 1 to 1.9 R from element 0, one way or the other.
    const Vec3 sep = sim.elements().position[1] + sim.contacts().image_offset(p) - sim.elements().position[0];
    EXPECT_NEAR(std::abs(sep.y()), 1.9 * DoubleImage::r, 1e-15);
  }
}

TEST(Periodic, DoubleImageForceIsSumOfTwoIndependentContacts) {
  DoubleImage d;
  const Simulation& sim = d.q.sim;
  const ContactParams c = frictional_contact();
  // At initialize (t = 0) each contact has overlap 0.1 R, no normal velocity
  // and an unstretched spring: force on sphere 0 = -fn n + ct vt. The normal
  // parts (n = +y and -y) cancel; the tangential parts add.
  const double fn = c.kn * 0.1 * DoubleImage::r;
  const double ft = c.ct * DoubleImage::vt;
  const Vec3 expected(2.0 * ft, 0.0, 0.0);
  const Vec3& total = sim.clumps().force[0];
  EXPECT_LT(std::abs(total.x() - expected.x()), 1e-9 * ft);
  EXPECT_LT(std::hypot(total.y(), total.z()), 1e-9 * fn);
  EXPECT_LT(sim.clumps().torque[0].norm(), 1e-9 * ft * DoubleImage::r);
  EXPECT_EQ(sim.clumps().force[1], Vec3(-total));
  for (std::size_t p : contacts_between(sim, 0, 1)) {
    const Vec3& f = sim.contacts().force_on_first[p];
    EXPECT_NEAR(std::abs(f.y()), fn, 1e-9 * fn);
    EXPECT_NEAR(f.x(), ft, 1e-9 * ft);
  }

  // The same forces from two separate spheres placed at the two image positions (no periodic axis).
  QuietSimulation ref(DoubleImage::params());
  const TemplateId t = ref.sim.add_template(ClumpTemplate::sphere(DoubleImage::r, kDensity));
  ref.sim.add_clump(t, at(Vec3(0.0, 0.5 * DoubleImage::r, 0.0)));
  ref.sim.add_clump(t, at(Vec3(0.0, 2.4 * DoubleImage::r, 0.0), Vec3(DoubleImage::vt, 0.0, 0.0)));
  ref.sim.add_clump(t, at(Vec3(0.0, 2.4 * DoubleImage::r - DoubleImage::length, 0.0), Vec3(DoubleImage::vt, 0.0, 0.0)));
  ref.sim.initialize();
  EXPECT_LT((ref.sim.clumps().force[0] - total).norm(), 1e-12 * fn);
}

TEST(Periodic, DoubleImageContactsKeepSeparateMirrorConsistentSpringsAndStayBounded) {
  DoubleImage d;
  Simulation& sim = d.q.sim;
  double max_relative_speed = 0.0;
  double max_speed = 0.0;
  double max_sliding = 0.0;  // largest relative tangential displacement u = x1 - x0
  for (int k = 0; k < 4000; ++k) {
    sim.step();
    const Vec3 rel = sim.clumps().velocity[1] - sim.clumps().velocity[0];
    max_relative_speed = std::max(max_relative_speed, rel.norm());
    max_speed = std::max({max_speed, sim.clumps().velocity[0].norm(), sim.clumps().velocity[1].norm()});
    const std::vector<std::size_t> pair = contacts_between(sim, 0, 1);
    ASSERT_EQ(pair.size(), 2u) << "step " << k;
    const ContactStore& cs = sim.contacts();
    const Vec3& s0 = cs.tangential_spring[pair[0]];
    const Vec3& s1 = cs.tangential_spring[pair[1]];
    const Vec3& f0 = cs.force_on_first[pair[0]];
    const Vec3& f1 = cs.force_on_first[pair[1]];
    max_sliding = std::max(max_sliding, std::abs(sim.clumps().position[1].x() - sim.clumps().position[0].x()));
    if (k == 10 || k == 1000 || k == 3999) {
      SCOPED_TRACE("step " + std::to_string(k));
      // Both springs carry load. The image contact is the mirror image of the
      // direct one through the plane normal to y (n -> n with y reversed), so
      // its spring and force are the mirror images: x and z equal, y opposite.
      const Vec3 mirror(1.0, -1.0, 1.0);
      EXPECT_GT(s0.norm(), 1e-10);
      EXPECT_GT(s1.norm(), 1e-10);
      EXPECT_LT((s1 - s0.cwiseProduct(mirror)).norm(), 1e-6 * s0.norm());
      EXPECT_LT((f1 - f0.cwiseProduct(mirror)).norm(), 1e-6 * f0.norm());
      EXPECT_GT(std::abs(f0.y()), 0.5 * 10.0 * 0.1 * DoubleImage::r);
      EXPECT_EQ(sim.clumps().force[0], Vec3(f0 + f1));
    }
  }
  std::printf("double image: max relative speed %.3e m/s (initial %.3e), max speed %.3e m/s\n", max_relative_speed,
              DoubleImage::vt, max_speed);
  // The relative tangential motion is a damped oscillator held by both contacts:
  // (m/2) u'' = -2 (k u + ct u'), with k = kt - fn/d (the compressed normal spring,
  // tilted by u/d, softens it). Its first peak is u_max = vt/w exp(-z/sqrt(1-z^2) atan(sqrt(1-z^2)/z)).
  // One shared spring (or one contact) would give a peak sqrt(2) larger.
  const ContactParams c = frictional_contact();
  const double m = sphere_mass(DoubleImage::r);
  const double k = c.kt - c.kn * 0.1 * DoubleImage::r / (1.9 * DoubleImage::r);
  const double w = std::sqrt(4.0 * k / m);
  const double z = 2.0 * c.ct / (m * w);
  const double zz = std::sqrt(1.0 - z * z);
  const double u_max = DoubleImage::vt / w * std::exp(-z / zz * std::atan(zz / z));
  std::printf("double image: peak sliding %.4e m, damped oscillator of two contacts %.4e m\n", max_sliding, u_max);
  EXPECT_LT(relative_error(max_sliding, u_max), 0.01);
  EXPECT_GT(sim.rebuilds(), 20u) << "the histories should be carried across many rebuilds";
  EXPECT_LE(max_relative_speed, DoubleImage::vt * (1.0 + 1e-9));
  EXPECT_LE(max_speed, DoubleImage::vt * (1.0 + 1e-9));
}

// Sphere 0 spins about z between sphere 1 and its image: the two contact points
// slide in opposite directions, so the two springs are opposite (the set-up is
// symmetric under a half turn about z through sphere 0). A common drift along z
// forces a rebuild every step: each history must follow its own contact.
TEST(Periodic, DoubleImageContactsWithOppositeSlidingKeepTheirOwnHistories) {
  DoubleImage d(Vec3::Zero(), Vec3(0.0, 0.0, DoubleImage::vt / DoubleImage::r), Vec3(0.0, 0.0, 0.01));
  Simulation& sim = d.q.sim;
  const Vec3 half_turn(-1.0, -1.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    sim.step();
    const std::vector<std::size_t> pair = contacts_between(sim, 0, 1);
    ASSERT_EQ(pair.size(), 2u);
    const ContactStore& cs = sim.contacts();
    const Vec3& s0 = cs.tangential_spring[pair[0]];
    const Vec3& s1 = cs.tangential_spring[pair[1]];
    if (k % 100 != 99) continue;
    SCOPED_TRACE("step " + std::to_string(k));
    EXPECT_GT(s0.norm(), 1e-10);
    EXPECT_LT((s1 - s0.cwiseProduct(half_turn)).norm(), 1e-6 * s0.norm());
    EXPECT_LT((cs.force_on_first[pair[1]] - cs.force_on_first[pair[0]].cwiseProduct(half_turn)).norm(),
              1e-6 * cs.force_on_first[pair[0]].norm());
    // Net force on sphere 0 cancels (no drift in x or y), the torques add.
    EXPECT_LT(std::hypot(sim.clumps().velocity[0].x(), sim.clumps().velocity[0].y()), 1e-9 * DoubleImage::vt);
  }
  EXPECT_GE(sim.rebuilds(), 1000u);
  EXPECT_LT(sim.clumps().angular_velocity[0].z(), 0.99 * DoubleImage::vt / DoubleImage::r)
      << "the springs should brake the spin";
}

// The same double contact drifting fast along the periodic axis, so that the
// clumps run 32 periods out and are wrapped back into the box (image counts
// kept). The list keeps no image keys: the history is keyed at the rebuild
// from the shifts and the image counts the list was built with, before the
// wrap. Each spring must follow the run without the drift through the wraps
// (rounding apart: the positions differ in magnitude); a history keyed after
// the wrap would restart from zero.
TEST(Periodic, DoubleImageHistoriesFollowTheirContactsThroughWrapsIntoTheBox) {
  // Sphere 1 slides past sphere 0 and its image: both springs stay stretched.
  DoubleImage still;
  DoubleImage drifting(Vec3(DoubleImage::vt, 0.0, 0.0), Vec3::Zero(), Vec3(0.0, 20.0, 0.0));
  Simulation& a = still.q.sim;
  Simulation& b = drifting.q.sim;
  int wraps = 0;
  double spring_at_wraps = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3000; ++k) {
    const Image before = b.clumps().image[0];
    a.step();
    b.step();
    const bool wrapped = b.clumps().image[0] != before;
    wraps += wrapped;
    const std::vector<std::size_t> pa = contacts_between(a, 0, 1);
    const std::vector<std::size_t> pb = contacts_between(b, 0, 1);
    ASSERT_EQ(pa.size(), 2u);
    ASSERT_EQ(pb.size(), 2u);
    // The two contacts by the sign of their image offsets, the same in both runs.
    const auto by_side = [](const Simulation& sim, std::vector<std::size_t> pair) {
      const auto y = [&](std::size_t p) {
        return sim.elements().position[1].y() + sim.contacts().image_offset(p).y() - sim.elements().position[0].y();
      };
      if (y(pair[0]) > y(pair[1])) std::swap(pair[0], pair[1]);
      return pair;
    };
    const std::vector<std::size_t> qa = by_side(a, pa);
    const std::vector<std::size_t> qb = by_side(b, pb);
    for (int side = 0; side < 2; ++side) {
      const Vec3& sa = a.contacts().tangential_spring[qa[side]];
      const Vec3& sb = b.contacts().tangential_spring[qb[side]];
      ASSERT_LT((sa - sb).norm(), 1e-6 * sa.norm() + 1e-18) << "step " << k << " side " << side;
      if (wrapped) spring_at_wraps = std::min(spring_at_wraps, sa.norm());
    }
  }
  std::printf("%d wraps; the smallest spring at a wrap %.3g m\n", wraps, spring_at_wraps);
  EXPECT_GE(wraps, 1) << "the drift should take the clumps out far enough to be wrapped back";
  EXPECT_GT(spring_at_wraps, 1e-10) << "the springs should be stretched when the clumps are wrapped";
}

// A slab one grain thick along a periodic y axis under gravity on a floor:
// grains touch neighbours directly and through images at once. An engine that
// keys contact history by partner alone throws grains out of such a bed.
TEST(Periodic, OneGrainThickSlabSettlesWithoutThrowingGrains) {
  SimulationParams p = quiet_params(1.0e-6, table3_contact());
  p.gravity = Vec3(0.0, 0.0, -9.81);
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  const double r_min = 3.5e-5;
  const double r_max = 4.5e-5;
  const double length = 1.0e-4;  // about 1.1 grain diameters: one grain thick
  const double a = 2.0 * r_max + 2.0e-6;
  const int per_row = 16;
  const int rows = 3;
  const double width = per_row * a;
  sim.set_periodic(1, 0.0, length);
  Wall floor;
  floor.name = "floor";
  sim.add_wall(floor);
  Wall left;
  left.name = "left";
  left.normal = Vec3::UnitX();
  sim.add_wall(left);
  Wall right;
  right.name = "right";
  right.point = Vec3(width, 0.0, 0.0);
  right.normal = -Vec3::UnitX();
  sim.add_wall(right);
  std::mt19937 gen(77);
  for (int row = 0; row < rows; ++row)
    for (int i = 0; i < per_row - (row % 2); ++i) {
      const double radius = uniform(gen, r_min, r_max);
      const Vec3 x((i + 0.5 + 0.5 * (row % 2)) * a, uniform(gen, 0.0, length),
                   r_max + 1.0e-6 + row * a * std::sqrt(3.0) / 2.0);
      sim.add_clump(sim.add_template(ClumpTemplate::sphere(radius, kDensity)), at(x));
    }
  sim.initialize();
  double max_speed = 0.0;
  std::size_t most_double = 0;  // pairs touching through two images at once
  for (int k = 0; k < 20000; ++k) {
    sim.step();
    if (k % 10 != 0) continue;
    for (const Vec3& v : sim.clumps().velocity) max_speed = std::max(max_speed, v.norm());
    const ContactStore& cs = sim.contacts();
    std::size_t doubles = 0;
    for (std::size_t c = 0; c + 1 < cs.size(); ++c)
      for (std::size_t e = c + 1; e < cs.size() && cs.first[e] == cs.first[c]; ++e)
        doubles += cs.second[e] == cs.second[c] && cs.force_on_first[c].squaredNorm() > 0.0 &&
                   cs.force_on_first[e].squaredNorm() > 0.0;
    most_double = std::max(most_double, doubles);
  }
  std::printf("thin slab: %zu grains, max speed %.3e m/s, up to %zu pairs touching through two images\n",
              sim.clumps().size(), max_speed, most_double);
  EXPECT_GT(most_double, 0u) << "the set-up should produce pairs touching directly and through an image";
  EXPECT_LT(max_speed, 0.05);
  std::printf("final KE %.3e J\n", sim.kinetic_energy());
}

// Stored positions drift unwrapped, and a pair stores its image shift in a byte
// per axis. A sphere passing a fixed one along a short periodic axis, 200
// periods in all, within the skin of it at every pass but never touching:
// without the wrap back after 32 periods its shift would pass 127 and the
// search would throw. The wraps come at the same steps for any skin.
struct LongDrift {
  Vec3 position, velocity;
  std::uint64_t rebuilds = 0;
  int candidate_steps = 0;  // steps with the pair in the list
};

LongDrift long_drift(double skin) {
  const double r = 1.0e-4;
  const double length = 5.0 * r;
  SimulationParams p = quiet_params(1.0e-6, frictional_contact());
  p.skin = skin;
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  sim.set_periodic(0, 0.0, length);
  const TemplateId t = sim.add_template(ClumpTemplate::sphere(r, kDensity));
  ClumpInit fixed = at(Vec3(0.5 * length, 0.0, 0.0));
  fixed.fixed = true;
  sim.add_clump(t, fixed);
  sim.add_clump(t, at(Vec3(0.0, 2.0 * r + 0.5e-6, 0.0), Vec3(5.0, 0.0, 0.0)));
  sim.initialize();
  LongDrift out;
  for (int k = 0; k < 20000; ++k) {
    sim.step();
    out.candidate_steps += !contacts_between(sim, 0, 1).empty();
    EXPECT_EQ(sim.clumps().velocity[1], Vec3(5.0, 0.0, 0.0)) << "step " << k << ": the spheres must never touch";
    if (testing::Test::HasFailure()) break;
  }
  out.position = sim.clumps().position[1];
  out.velocity = sim.clumps().velocity[1];
  out.rebuilds = sim.rebuilds();
  return out;
}

TEST(Periodic, LongDriftIsWrappedBackBeforeImageShiftsOverflow) {
  const double length = 5.0e-4;
  LongDrift thin, thick;
  ASSERT_NO_THROW(thin = long_drift(1.0e-6));
  ASSERT_NO_THROW(thick = long_drift(4.0e-6));
  std::printf(
      "long drift: x = %.6e m after 0.1 m of travel (%.0f periods); %llu / %llu rebuilds; pair listed %d steps\n",
      thin.position.x(), 0.1 / length, static_cast<unsigned long long>(thin.rebuilds),
      static_cast<unsigned long long>(thick.rebuilds), thin.candidate_steps);
  EXPECT_GT(thin.position.x(), -33.0 * length);
  EXPECT_LT(thin.position.x(), 34.0 * length);
  EXPECT_GT(thin.candidate_steps, 1000) << "the pair should be a candidate at every pass";
  EXPECT_GT(thin.rebuilds, thick.rebuilds);
  EXPECT_EQ(thin.position, thick.position) << "the wraps should not depend on the skin";
}

}  // namespace
}  // namespace regolith::test
