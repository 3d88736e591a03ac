// Grain-library clumps in the engine: templates made from the built-in default
// library keep the fitted spheres and the voxel mass properties, pass the
// engine's checks, and a clump dropped on a floor comes to rest.
#include "engine/grain_library_templates.hpp"
#include "engine/simulation.hpp"
#include "preprocessing/default_library.hpp"

#include <gtest/gtest.h>

using namespace regolith;

TEST(GrainLibraryTemplates, DefaultLibraryClumpsRunInTheEngine) {
  const prep::GrainLibrary library = prep::make_default_grain_library(Executor(2));
  const std::vector<ClumpTemplate> templates = clump_templates_from_library(library);
  ASSERT_EQ(templates.size(), library.grains.size());
  ASSERT_GT(templates.size(), 10u);
  for (std::size_t k = 0; k < templates.size(); ++k) {
    const ClumpTemplate& t = templates[k];
    EXPECT_EQ(t.size(), library.grains[k].radii.size());
    EXPECT_NEAR(t.mass, library.grains[k].mass.mass, 1e-12 * t.mass);
    EXPECT_GT(t.mass, 0.0);
    EXPECT_LE(t.inertia[0], t.inertia[1]);  // ascending principal moments
    EXPECT_LE(t.inertia[1], t.inertia[2]);
    // Triangle inequality of a rigid body's principal moments.
    EXPECT_LE(t.inertia[2], t.inertia[0] + t.inertia[1] * (1 + 1e-9));
  }
  SimulationParams p;
  p.threads = 1;
  Simulation sim(p);
  const TemplateId shape = sim.add_template(templates[0]);
  ClumpInit init;
  init.position = Vec3(0, 0, 2.0 * templates[0].bounding_radius());
  sim.add_clump(shape, init);
  sim.add_wall(Wall{"floor", Vec3::Zero(), Vec3::UnitZ()});
  sim.initialize();
  // The clump tumbles before it rests, a chaotic motion: when it comes to rest
  // moves by 10,000 steps or more with a change in the last bit of a force.
  const double at_rest = 1e-6 * templates[0].mass * 9.81 * init.position.z();
  do {
    sim.step(10000);
  } while (!(sim.kinetic_energy() < at_rest) && sim.steps_done() < 200000);
  EXPECT_LT(sim.kinetic_energy(), at_rest) << "not at rest after " << sim.steps_done() << " steps";
  EXPECT_GT(sim.clumps().position[0].z(), 0.0);
  EXPECT_LT(sim.clumps().position[0].z(), init.position.z());
}
