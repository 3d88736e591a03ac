// The batched pair pass (kernels/pair_force_batch.hpp) runs the paper's law on
// several pairs at once in vector registers. It must give the bits of the
// pair-by-pair pass (kernels/pair_force_pass.hpp) in everything it writes:
// each pair's force and torque slots, its spring and its live flag, and each
// clump's row sums, on pairs that touch, stick, slide, part and touch through
// a periodic image, at one thread and two.
#include "support.hpp"

#include "engine/integrator.hpp"
#include "kernels/contact_models.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace regolith::test {
namespace {

static_assert(BatchedModel<LinearSpringDashpot>);
// Models with a rolling history or a pull apart keep the pair-by-pair pass.
static_assert(!BatchedModel<LinearWithTerms<true, false>>);
static_assert(!BatchedModel<LinearWithTerms<false, true>>);
static_assert(!BatchedModel<LinearWithTerms<true, true>>);

/// Everything a pass writes.
struct PassResult {
  ContactStore contacts;
  std::vector<Vec3> clump_force, clump_torque;
};

void expect_same(const PassResult& a, const PassResult& b, const char* what) {
  for (std::size_t p = 0; p < a.contacts.size(); ++p) {
    ASSERT_TRUE(same_bits(a.contacts.force_on_first[p], b.contacts.force_on_first[p])) << what << ": force, pair " << p;
    ASSERT_TRUE(same_bits(a.contacts.torque_on_second[p], b.contacts.torque_on_second[p]))
        << what << ": torque on second, pair " << p;
    ASSERT_TRUE(same_bits(a.contacts.tangential_spring[p], b.contacts.tangential_spring[p]))
        << what << ": spring, pair " << p;
    ASSERT_EQ(a.contacts.slots_live[p], b.contacts.slots_live[p]) << what << ": live flag, pair " << p;
  }
  for (std::size_t c = 0; c < a.clump_force.size(); ++c) {
    ASSERT_TRUE(same_bits(a.clump_force[c], b.clump_force[c])) << what << ": clump force " << c;
    ASSERT_TRUE(same_bits(a.clump_torque[c], b.clump_torque[c])) << what << ": clump torque " << c;
  }
}

TEST(PairBatch, GivesTheBitsOfThePairByPairPass) {
  SimulationParams p = quiet_params(1e-6, table3_contact());
  p.gravity = Vec3(0.0, 0.0, -200.0);
  QuietSimulation q(p);
  Simulation& sim = q.sim;
  // Spheres and four-sphere clumps of mixed sizes in a box periodic along x
  // and y, thrown at each other and spun, falling onto a floor.
  const double r = 40e-6;
  const double a = 2.6 * r;
  const double length = 5.0 * a;
  sim.set_periodic(0, 0.0, length);
  sim.set_periodic(1, 0.0, length);
  sim.add_wall(plane_wall("floor", Vec3::Zero(), Vec3::UnitZ()));
  std::mt19937 gen(5);
  std::vector<TemplateId> kinds;
  for (int k = 0; k < 4; ++k) kinds.push_back(sim.add_template(ClumpTemplate::sphere((0.6 + 0.15 * k) * r, kDensity)));
  kinds.push_back(sim.add_template(four_sphere_clump(0.5 * r)));
  for (int x = 0; x < 5; ++x)
    for (int y = 0; y < 5; ++y)
      for (int z = 0; z < 8; ++z) {
        const Vec3 site((x + 0.5) * a, (y + 0.5) * a, (z + 1.0) * a);
        const Vec3 v(uniform(gen, -0.05, 0.05), uniform(gen, -0.05, 0.05), uniform(gen, -0.05, 0.05));
        const Vec3 w(uniform(gen, -800, 800), uniform(gen, -800, 800), uniform(gen, -800, 800));
        sim.add_clump(kinds[(x + 2 * y + 3 * z) % kinds.size()], at(site, v, w));
      }
  sim.initialize();
  ASSERT_TRUE(q.warnings.empty()) << q.warnings.front();

  std::size_t touching = 0, sliding = 0, through_image = 0, parted = 0, batched_pairs = 0;
  for (int round = 0; round < 10; ++round) {
    sim.step(600);
    // The records for the state as the step left it (after its closing half
    // kick, which the records follow only at the next placement).
    // A bed of clumps keeps none (Simulation::initialize); this copy does.
    ElementStore elements = sim.elements();
    elements.record.resize(elements.size());
    fill_element_records(Executor(1), sim.clumps(), elements);
    const BodyView body{elements.position,     elements.radius,       elements.owner,
                        sim.clumps().position, sim.clumps().velocity, sim.clumps().angular_velocity};
    const BodyView with_records{body.element_position, body.element_radius, body.element_owner,
                                body.clump_position,   body.clump_velocity, body.clump_angular_velocity,
                                elements.record};
    const ClumpRanges ranges{sim.clumps().first_element, sim.clumps().element_count};
    const std::size_t clumps = sim.clumps().size();
    // The list as the step left it, but every third pair marked live with
    // stale slots and spring: those that are apart must be cleared as they part.
    ContactStore base = sim.contacts();
    ASSERT_EQ(base.slots_live.size(), base.size());
    for (std::size_t k = 0; k < base.size(); k += 3)
      if (!base.slots_live[k]) {
        base.slots_live[k] = 1;
        base.force_on_first[k] = base.torque_on_second[k] = base.tangential_spring[k] = Vec3::Constant(1.0);
      }
    const auto run = [&](auto&& pass) {
      PassResult out{base, std::vector<Vec3>(clumps), std::vector<Vec3>(clumps)};
      pass(out);
      return out;
    };
    const PassResult pair_by_pair = run([&](PassResult& out) {
      pair_force_range<LinearSpringDashpot, false>(0, clumps, body, p.contact, p.time_step, out.contacts,
                                                   RowSums{ranges, out.clump_force, out.clump_torque, {}, {}});
    });
    // The batch reading the arrays, then the records.
    for (const BodyView* source : {&body, &with_records}) {
      const bool records = source == &with_records;
      const PassResult batched = run([&](PassResult& out) {
        pair_force_batched_range<LinearSpringDashpot>(0, clumps, *source, p.contact, p.time_step, out.contacts, ranges,
                                                      out.clump_force, out.clump_torque);
      });
      expect_same(pair_by_pair, batched, records ? "batched from records, one range" : "batched, one range");
      // The pass as the engine calls it, split between threads in ranges of clumps.
      for (int threads : {1, 2}) {
        const PassResult pass = run([&](PassResult& out) {
          pair_force_pass<LinearSpringDashpot>(Executor(threads), *source, p.contact, p.time_step, out.contacts,
                                               RowSums{ranges, out.clump_force, out.clump_torque, {}, {}});
        });
        expect_same(pair_by_pair, pass, threads == 1 ? "pass, 1 thread" : "pass, 2 threads");
      }
    }
    // What the rounds covered.
    const ContactStore& after = pair_by_pair.contacts;
    for (std::size_t k = 0; k < after.size(); ++k) {
      const bool touches = !after.force_on_first[k].isZero(0.0);
      parted += base.slots_live[k] && !after.slots_live[k];
      if (!touches) continue;
      ++touching;
      const ImageShift& s = after.image_shift[k];
      through_image += s[0] != 0 || s[1] != 0 || s[2] != 0;
      const Vec3 d =
          sim.elements().position[after.second[k]] + after.image_offset(k) - sim.elements().position[after.first[k]];
      const Vec3 n = d.normalized();
      const Vec3& f = after.force_on_first[k];
      const double fn = -f.dot(n);
      const Vec3 ft = f + fn * n;
      sliding += fn > 0.0 && ft.norm() >= p.contact.friction * fn * (1.0 - 1e-9);
    }
    batched_pairs += base.size();
  }
  std::printf("%zu candidate pairs over 10 rounds: %zu touching (%zu sliding, %zu through an image), %zu parted\n",
              batched_pairs, touching, sliding, through_image, parted);
  EXPECT_GT(touching, 500u);
  EXPECT_GT(sliding, 20u);
  EXPECT_GT(through_image, 20u);
  EXPECT_GT(parted, 5u);
}

// The step's placement (kick_drift_place) writes every element's record as
// fill_element_records would from the state it leaves: spheres, clumps with
// unequal moments (solved four at a time) and a fixed clump.
TEST(ElementRecords, PlacementLeavesThemCurrent) {
  QuietSimulation q(quiet_params(1e-6, table3_contact()));
  Simulation& sim = q.sim;
  const TemplateId sphere = sim.add_template(ClumpTemplate::sphere(40e-6, kDensity));
  const TemplateId clump = sim.add_template(four_sphere_clump(20e-6));
  std::mt19937 gen(11);
  for (int k = 0; k < 11; ++k) {
    const Vec3 v(uniform(gen, -0.05, 0.05), uniform(gen, -0.05, 0.05), uniform(gen, -0.05, 0.05));
    const Vec3 w(uniform(gen, -800, 800), uniform(gen, -800, 800), uniform(gen, -800, 800));
    sim.add_clump(k % 3 == 0 ? sphere : clump, at(Vec3(200e-6 * k, 0.0, 0.0), v, w));
  }
  sim.set_fixed(4, true);
  sim.initialize();
  ClumpStore clumps = sim.clumps();
  ElementStore elements = sim.elements();
  // A bed of clumps keeps no records (Simulation::initialize); this copy does.
  EXPECT_TRUE(elements.record.empty());
  elements.record.resize(elements.size());
  for (std::size_t c = 0; c < clumps.size(); ++c) clumps.force[c] = clumps.torque[c] = Vec3(1e-9, -2e-9, 3e-9);
  const std::vector<Vec3> reference = elements.position;
  const std::vector<double> margin(clumps.size(), 1e-6);
  for (int threads : {1, 2}) {
    kick_drift_place(Executor(threads), clumps, elements, Vec3(0, 0, -9.81), 0.5e-6, 1e-6, reference, margin);
    ElementStore fresh = elements;
    fill_element_records(Executor(1), clumps, fresh);
    for (std::size_t e = 0; e < elements.size(); ++e) {
      const ElementRecord& a = elements.record[e];
      const ElementRecord& b = fresh.record[e];
      const std::array<double, 13> x{a.x, a.y, a.z, a.radius, a.vx, a.vy, a.vz, a.wx, a.wy, a.wz, a.ax, a.ay, a.az};
      const std::array<double, 13> y{b.x, b.y, b.z, b.radius, b.vx, b.vy, b.vz, b.wx, b.wy, b.wz, b.ax, b.ay, b.az};
      for (std::size_t k = 0; k < x.size(); ++k)
        ASSERT_EQ(bits(x[k]), bits(y[k])) << "element " << e << ", field " << k << ", " << threads << " thread(s)";
    }
  }
  // The clumps moved and turned: the records are not those of the initial state.
  EXPECT_NE(elements.record[1].wx, sim.clumps().angular_velocity[sim.elements().owner[1]].x());
}

}  // namespace
}  // namespace regolith::test
