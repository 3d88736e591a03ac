// Thread-count independence: every parallel loop writes only its own slots and
// every reduction has a fixed association, so one thread and two threads must
// give bitwise identical trajectories. The system is large enough that the
// loops really split (more clumps, elements and candidate pairs than the
// executor's grain sizes: 1024 clumps, 2048 elements, 4096 pairs).
#include "support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace regolith::test {
namespace {

struct Snapshot {
  std::vector<Vec3> position, velocity, angular_velocity, element_force, element_torque;
  std::vector<Quat> orientation;
  std::vector<Image> image;
  std::size_t elements = 0;
  std::size_t candidate_pairs = 0;
  std::size_t touching = 0;
  std::size_t max_touching = 0;
  std::uint64_t rebuilds = 0;
  double kinetic_energy = 0.0;
  MemoryUse memory;
};

/// `steps` steps in calls of step(chunk).
Snapshot run(int threads, int steps, int chunk = 100) {
  SimulationParams p = quiet_params(1.0e-6, table3_contact());
  p.gravity = Vec3(0.0, 0.0, -9.81);
  p.threads = threads;
  p.skin = 4.0e-5;  // a generous skin: many candidate pairs, so the pair pass splits too
  QuietSimulation q(p);
  Simulation& sim = q.sim;

  const double r = 4.0e-5;
  std::vector<TemplateId> shapes;
  for (double radius : {3.0e-5, 3.5e-5, 4.0e-5, 4.5e-5})
    shapes.push_back(sim.add_template(ClumpTemplate::sphere(radius, kDensity)));
  {
    const std::array<Vec3, 2> c{Vec3(0.0, 0.0, 0.0), Vec3(1.8 * r, 0.0, 0.0)};
    const std::array<double, 2> rad{r, 0.8 * r};
    shapes.push_back(sim.add_template(ClumpTemplate::from_spheres(c, rad, kDensity)));
  }
  {
    const std::array<Vec3, 3> c{Vec3(0.0, 0.0, 0.0), Vec3(1.7 * r, 0.0, 0.0), Vec3(0.0, 1.6 * r, 0.0)};
    const std::array<double, 3> rad{0.9 * r, 0.8 * r, 0.7 * r};
    shapes.push_back(sim.add_template(ClumpTemplate::from_spheres(c, rad, kDensity)));
  }
  // Sites of a lattice about one sphere diameter apart; at each, a random
  // shape in a random orientation, kept only if it overlaps nothing placed so
  // far (brute force, periodic along x), else the site is left empty.
  const double a = 2.0 * 4.5e-5 + 4.0e-6;
  const int nx = 20, ny = 10, nz = 16;
  const double width = nx * a;
  const double depth = ny * a;
  sim.set_periodic(0, 0.0, width);
  Wall floor;
  floor.name = "floor";
  sim.add_wall(floor);
  Wall front;
  front.name = "front";
  front.normal = Vec3::UnitY();
  sim.add_wall(front);
  Wall back;
  back.name = "back";
  back.point = Vec3(0.0, depth, 0.0);
  back.normal = -Vec3::UnitY();
  sim.add_wall(back);

  std::mt19937 gen(99);
  std::vector<Vec3> placed;
  std::vector<double> placed_r;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const unsigned pick = gen() % 10;  // half spheres, 3/10 pairs, 2/10 triples
        const TemplateId t = pick < 5 ? shapes[pick % 4] : (pick < 8 ? shapes[4] : shapes[5]);
        ClumpInit init =
            at(Vec3((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a + 1.0e-6),
               Vec3(uniform(gen, -0.2, 0.2), uniform(gen, -0.2, 0.2), uniform(gen, -0.2, 0.2)),
               Vec3(uniform(gen, -300.0, 300.0), uniform(gen, -300.0, 300.0), uniform(gen, -300.0, 300.0)));
        init.orientation =
            Quat(uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0))
                .normalized();
        const ClumpTemplate& shape = sim.templates()[t];
        bool fits = true;
        for (std::size_t e = 0; e < shape.size() && fits; ++e) {
          const Vec3 x = init.position + init.orientation * shape.offsets[e];
          const double re = shape.radii[e];
          fits = x.z() > re && x.y() > re && x.y() < depth - re;
          for (std::size_t o = 0; o < placed.size() && fits; ++o) {
            Vec3 d = x - placed[o];
            d.x() -= width * std::round(d.x() / width);
            fits = d.norm() > re + placed_r[o] + 1.0e-6;
          }
        }
        if (!fits) continue;
        for (std::size_t e = 0; e < shape.size(); ++e) {
          placed.push_back(init.position + init.orientation * shape.offsets[e]);
          placed_r.push_back(shape.radii[e]);
        }
        sim.add_clump(t, init);
      }
  sim.initialize();
  Snapshot s;
  for (int k = 0; k < steps; k += chunk) {
    sim.step(static_cast<std::size_t>(chunk));
    s.max_touching = std::max(s.max_touching, sim.touching_pairs());
  }
  const ClumpStore& c = sim.clumps();
  s.position = c.position;
  s.velocity = c.velocity;
  s.angular_velocity = c.angular_velocity;
  s.orientation = c.orientation;
  s.image = c.image;
  s.element_force = sim.elements().force;
  s.element_torque = sim.elements().torque;
  s.elements = sim.elements().size();
  s.candidate_pairs = sim.contacts().size();
  s.touching = sim.touching_pairs();
  s.rebuilds = sim.rebuilds();
  s.kinetic_energy = sim.kinetic_energy();
  s.memory = sim.memory_use();
  return s;
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(Determinism, OneAndTwoThreadsGiveBitwiseIdenticalState) {
  const int steps = 2000;
  const Snapshot one = run(1, steps);
  const Snapshot two = run(2, steps);
  // The loops must really be split for the comparison to mean anything.
  EXPECT_GT(one.position.size(), 1024u);
  EXPECT_GT(one.elements, 2048u);
  EXPECT_GT(one.candidate_pairs, 4096u);
  EXPECT_GT(one.touching, 0u) << "the clumps must actually collide";
  EXPECT_GT(one.max_touching, 50u) << "the clumps must actually collide";
  EXPECT_GT(one.rebuilds, 1u);

  EXPECT_TRUE(bitwise_equal(one.position, two.position));
  EXPECT_TRUE(bitwise_equal(one.velocity, two.velocity));
  EXPECT_TRUE(bitwise_equal(one.angular_velocity, two.angular_velocity));
  EXPECT_TRUE(bitwise_equal(one.orientation, two.orientation));
  EXPECT_TRUE(bitwise_equal(one.image, two.image));
  EXPECT_TRUE(bitwise_equal(one.element_force, two.element_force));
  EXPECT_TRUE(bitwise_equal(one.element_torque, two.element_torque));
  EXPECT_EQ(one.candidate_pairs, two.candidate_pairs);
  EXPECT_EQ(one.touching, two.touching);
  EXPECT_EQ(one.rebuilds, two.rebuilds);
  EXPECT_EQ(std::memcmp(&one.kinetic_energy, &two.kinetic_energy, sizeof(double)), 0);
  std::printf("%zu clumps, %zu elements, %zu candidate pairs, %zu touching (max %zu), %llu rebuilds\n",
              one.position.size(), one.elements, one.candidate_pairs, one.touching, one.max_touching,
              static_cast<unsigned long long>(one.rebuilds));
}

// step(n) writes the element sums on its last step only; what a caller reads
// after it must be what n calls of step(1), each writing them, leave.
TEST(Determinism, ElementSumsAfterManyStepsPerCallEqualThoseOfOneStepPerCall) {
  const int steps = 300;
  const Snapshot many = run(2, steps, 100);
  const Snapshot one = run(2, steps, 1);
  EXPECT_TRUE(bitwise_equal(many.position, one.position));
  EXPECT_TRUE(bitwise_equal(many.element_force, one.element_force));
  EXPECT_TRUE(bitwise_equal(many.element_torque, one.element_torque));
  std::size_t loaded = 0;
  for (const Vec3& f : many.element_force) loaded += f.squaredNorm() > 0.0;
  EXPECT_GT(loaded, 100u) << "elements must carry contact forces for the comparison to mean anything";
}

// Between rebuilds the previous list keeps only what the history merge reads,
// and only for the pairs that carry history: per pair a second id, an image key
// and a tangential spring (40 bytes), against at least 89 in the current list;
// growth slack is bounded. Here most candidate pairs are apart at any rebuild.
TEST(Memory, PreviousListHoldsOnlyTheMergeKeys) {
  const Snapshot s = run(1, 1000);
  ASSERT_GT(s.rebuilds, 1u);
  const double pairs = static_cast<double>(s.candidate_pairs);
  const double rows = 4.0 * static_cast<double>(s.elements + 1);
  // The linear law keeps no rolling torque: the history is the tangential
  // spring alone, in both lists.
  const double merge_bytes = sizeof(ElementId) + sizeof(Image) + sizeof(Vec3);
  EXPECT_LE(static_cast<double>(s.memory.spare_contacts), 0.5 * merge_bytes * pairs + rows);
  // ids 8, image shift 4, spring 24, outputs 48 (the force and the torque on
  // second's clump), transposed index 4 and the live flag 1; no image key.
  const double list_bytes = 2 * sizeof(ElementId) + sizeof(ImageShift) + sizeof(Vec3) + 2 * sizeof(Vec3) +
                            sizeof(ContactId) + sizeof(std::uint8_t);
  EXPECT_GE(static_cast<double>(s.memory.contacts), list_bytes * pairs);
  EXPECT_LE(static_cast<double>(s.memory.contacts), 1.25 * list_bytes * pairs + 3.0 * rows);
  EXPECT_EQ(s.memory.total(), s.memory.elements + s.memory.clumps + s.memory.walls + s.memory.contacts +
                                  s.memory.spare_contacts + s.memory.grid);
  std::printf("per pair: %.0f bytes in the list, %.0f in the previous one; %.0f bytes per element in all\n",
              static_cast<double>(s.memory.contacts) / pairs, static_cast<double>(s.memory.spare_contacts) / pairs,
              static_cast<double>(s.memory.total()) / static_cast<double>(s.elements));
}

// A restored state's contact list must name elements of this system: the
// column index is rebuilt from it, and a bad id would be written out of range.
// A good state restores to the same column index as the run had.
TEST(State, RestoreRebuildsTheColumnIndexAndRefusesUnknownElements) {
  QuietSimulation q(quiet_params(1e-6, table3_contact()));
  const TemplateId t = q.sim.add_template(ClumpTemplate::sphere(40e-6, kDensity));
  for (int k = 0; k < 3; ++k) q.sim.add_clump(t, at(Vec3(79.8e-6 * k, 0, 0)));  // touching
  q.sim.initialize();
  q.sim.step(10);
  ASSERT_GT(q.sim.contacts().size(), 0u);
  const ContactStore before = q.sim.contacts();
  q.sim.restore_dynamic_state(q.sim.dynamic_state());
  EXPECT_EQ(q.sim.contacts().column_start, before.column_start);
  EXPECT_EQ(q.sim.contacts().column_pairs, before.column_pairs);
  DynamicState bad = q.sim.dynamic_state();
  bad.contacts.second[0] = 3;  // there are elements 0, 1 and 2
  EXPECT_THROW(q.sim.restore_dynamic_state(std::move(bad)), SetupError);
}

}  // namespace
}  // namespace regolith::test
