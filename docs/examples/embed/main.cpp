// Embedding example: a three-sphere clump dropped on a floor through the
// regolith library API. It checks its own result: the clump must come to rest
// on the floor, and the program exits nonzero otherwise (CI runs it).
#include "engine/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

int main() {
  using namespace regolith;
  SimulationParams params;  // the paper's Table 3 in SI units
  params.threads = 2;
  Simulation sim(params);

  const std::vector<Vec3> centres{{-4e-5, 0, 0}, {4e-5, 0, 0}, {0, 5e-5, 0}};
  const std::vector<double> radii{5e-5, 4e-5, 3e-5};
  const TemplateId shape = sim.add_template(ClumpTemplate::from_spheres(centres, radii, 2700.0));
  ClumpInit drop;
  drop.position = Vec3(0, 0, 5e-4);
  drop.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
  sim.add_clump(shape, drop);
  sim.add_wall(Wall{"floor", Vec3::Zero(), Vec3::UnitZ()});
  sim.initialize();

  double peak_speed = 0.0;
  for (int ms = 1; ms <= 100; ++ms) {
    sim.step(1000);
    peak_speed = std::max(peak_speed, sim.clumps().velocity[0].norm());
  }
  const double ke = sim.kinetic_energy();
  const double z = sim.clumps().position[0].z();
  std::printf("after %.3f s: clump centre at z = %.4g m, kinetic energy %.3g J (peak speed %.3g m/s)\n", sim.time(), z,
              ke, peak_speed);
  const double mgh = sim.clumps().mass[0] * 9.81 * 5e-4;
  if (!(ke < 1e-6 * mgh) || !(z > 0.0 && z < 5e-4)) {
    std::printf("FAIL: the clump did not come to rest on the floor\n");
    return 1;
  }
  std::printf("OK: at rest on the floor\n");
  return 0;
}
