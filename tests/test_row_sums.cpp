// The pair pass's row sums (RowSums): for each clump, the force and the torque
// about its centre of the pairs in its rows, and the same per element. They
// replace a per-pair slot for the torque on the first element's clump, so they
// must be that slot's sum exactly: the force sums bit for bit the sums of the
// pass's own force slots in list order, the torques those of lever x force from
// the pairs' geometry (to rounding), every pair evaluated once, and the same
// clump sums whether or not the element sums are asked for.
#include "support.hpp"

#include "kernels/contact_models.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace regolith::test {
namespace {

constexpr double kRadius = 40e-6;

/// A loose cloud of spheres and four-sphere clumps, spun, falling in on itself
/// and onto a floor under a strong gravity, so that its pairs touch, slide,
/// part and pack.
void fill_cloud(Simulation& sim) {
  sim.add_wall(plane_wall("floor", Vec3(0.0, 0.0, -5.0 * kRadius), Vec3::UnitZ()));
  const TemplateId sphere = sim.add_template(ClumpTemplate::sphere(kRadius, kDensity));
  const TemplateId clump = sim.add_template(four_sphere_clump(0.6 * kRadius));
  std::mt19937 gen(11);
  for (int x = 0; x < 6; ++x)
    for (int y = 0; y < 6; ++y)
      for (int z = 0; z < 4; ++z) {
        const Vec3 site = 2.3 * kRadius * Vec3(x - 2.5, y - 2.5, z - 1.5);
        const Vec3 v = -0.05 * site / (2.3 * kRadius) +
                       Vec3(uniform(gen, -0.02, 0.02), uniform(gen, -0.02, 0.02), uniform(gen, -0.02, 0.02));
        const Vec3 w(uniform(gen, -500, 500), uniform(gen, -500, 500), uniform(gen, -500, 500));
        sim.add_clump((x + y + z) % 3 ? clump : sphere, at(site, v, w));
      }
}

struct Sums {
  std::vector<Vec3> clump_force, clump_torque, element_force, element_torque;
};

void expect_same_bits(const Vec3& a, const Vec3& b, const char* what, std::size_t k) {
  for (int d = 0; d < 3; ++d) ASSERT_EQ(bits(a[d]), bits(b[d])) << what << " " << k << " component " << d;
}

TEST(RowSums, AreTheSumsOfEachClumpsRowsFromThePairPass) {
  SimulationParams p = quiet_params(1e-6, table3_contact());
  p.skin = kRadius;
  p.gravity = Vec3(0.0, 0.0, -100.0);
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  fill_cloud(sim);
  sim.initialize();
  ASSERT_TRUE(q.warnings.empty()) << q.warnings.front();
  const ClumpRanges ranges{sim.clumps().first_element, sim.clumps().element_count};
  const std::size_t clumps = sim.clumps().size();
  const std::size_t elements = sim.elements().size();
  std::size_t touching_seen = 0;
  for (int round = 0; round < 6; ++round) {
    sim.step(1000);
    const BodyView body{sim.elements().position, sim.elements().radius, sim.elements().owner,
                        sim.clumps().position,   sim.clumps().velocity, sim.clumps().angular_velocity};
    const std::span<const Vec3> x = sim.elements().position;
    const std::span<const double> r = sim.elements().radius;
    // Every pair live, every touching pair's force slot a sentinel: a pair the
    // pass skipped would keep it.
    ContactStore base = sim.contacts();
    base.slots_live.assign(base.size(), 1);
    const double sentinel = std::numeric_limits<double>::quiet_NaN();
    std::vector<std::uint8_t> touching(base.size());
    for (std::size_t k = 0; k < base.size(); ++k) {
      const Vec3 d = x[base.second[k]] + base.image_offset(k) - x[base.first[k]];
      touching[k] = d.norm() < r[base.first[k]] + r[base.second[k]];
      touching_seen += touching[k];
      if (touching[k]) base.force_on_first[k] = Vec3::Constant(sentinel);
    }
    const auto pass = [&](int threads, bool element_sums, ContactStore& contacts) {
      Sums s{std::vector<Vec3>(clumps), std::vector<Vec3>(clumps), std::vector<Vec3>(element_sums ? elements : 0),
             std::vector<Vec3>(element_sums ? elements : 0)};
      pair_force_pass<LinearSpringDashpot>(
          Executor(threads), body, p.contact, p.time_step, contacts,
          RowSums{ranges, s.clump_force, s.clump_torque, s.element_force, s.element_torque});
      return s;
    };
    ContactStore contacts = base;
    const Sums sums = pass(1, true, contacts);
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      ASSERT_TRUE(contacts.force_on_first[k].allFinite()) << "pair " << k << " was not evaluated";
      ASSERT_EQ(touching[k] != 0, !contacts.force_on_first[k].isZero(0.0)) << "pair " << k;
    }
    // The reference: each clump's rows and each element's row, in list order
    // from +0; the torque from the pair's geometry and the pass's force.
    for (std::size_t c = 0; c < clumps; ++c) {
      Vec3 f = Vec3::Zero();
      Vec3 t = Vec3::Zero();
      double scale = 0.0;
      const ElementId first = ranges.first_element[c];
      for (ElementId i = first; i < first + ranges.element_count[c]; ++i) {
        Vec3 fe = Vec3::Zero();
        for (ContactId k = contacts.row_start[i]; k < contacts.row_start[i + 1]; ++k) {
          const Vec3& force = contacts.force_on_first[k];
          f += force;
          fe += force;
          const Vec3 d = x[contacts.second[k]] + contacts.image_offset(k) - x[i];
          const double overlap = r[i] + r[contacts.second[k]] - d.norm();
          const Vec3 lever = body.element_arm(i) + (r[i] - 0.5 * overlap) * d.normalized();
          t += lever.cross(force);
          scale += lever.norm() * force.norm();
        }
        expect_same_bits(sums.element_force[i], fe, "element force", i);
      }
      expect_same_bits(sums.clump_force[c], f, "clump force", c);
      EXPECT_LE((sums.clump_torque[c] - t).norm(), 1e-12 * scale) << "clump " << c;
    }
    // The same clump sums without the element sums, and with two threads.
    for (int threads : {1, 2})
      for (bool element_sums : {false, true}) {
        ContactStore other_contacts = base;
        const Sums other = pass(threads, element_sums, other_contacts);
        for (std::size_t c = 0; c < clumps; ++c) {
          expect_same_bits(other.clump_force[c], sums.clump_force[c], "clump force", c);
          expect_same_bits(other.clump_torque[c], sums.clump_torque[c], "clump torque", c);
        }
        for (std::size_t e = 0; e < other.element_force.size(); ++e) {
          expect_same_bits(other.element_force[e], sums.element_force[e], "element force", e);
          expect_same_bits(other.element_torque[e], sums.element_torque[e], "element torque", e);
        }
      }
  }
  std::printf("%zu touching pairs seen over 6 rounds\n", touching_seen);
  EXPECT_GT(touching_seen, 200u) << "the cloud should pack into many contacts";
}

TEST(RowSums, ClumpRangesThatMissElementsAreRefused) {
  SimulationParams p = quiet_params(1e-6, table3_contact());
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  fill_cloud(sim);
  sim.initialize();
  ContactStore contacts = sim.contacts();
  const BodyView body{sim.elements().position, sim.elements().radius, sim.elements().owner,
                      sim.clumps().position,   sim.clumps().velocity, sim.clumps().angular_velocity};
  // All clumps but the last: its elements' rows would go unevaluated.
  const std::size_t kept = sim.clumps().size() - 1;
  std::vector<Vec3> f(kept), t(kept);
  const ClumpRanges fewer{std::span(sim.clumps().first_element).first(kept),
                          std::span(sim.clumps().element_count).first(kept)};
  EXPECT_THROW(pair_force_pass<LinearSpringDashpot>(Executor(1), body, p.contact, p.time_step, contacts,
                                                    RowSums{fewer, f, t, {}, {}}),
               std::logic_error);
}

}  // namespace
}  // namespace regolith::test
