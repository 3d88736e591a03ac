// Run parameters of a simulation, SI units throughout. Validated by
// Simulation::initialize(), which names the offending parameter.
#pragma once

#include "engine/types.hpp"
#include "kernels/contact_models.hpp"

#include <string>

namespace regolith {

struct SimulationParams {
  double time_step = 1.0e-6;             // s
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);  // m/s^2
  /// A name in kernels/contact_models.hpp, or "auto": the model with exactly the
  /// optional terms whose parameters are non-zero (rolling friction, cohesion).
  std::string contact_model = "auto";
  ContactParams contact{};  // Table 3 of the paper by default
  /// Verlet skin, m. 0 picks 0.2 x the smallest element radius. A pair is a
  /// candidate while its gap is below the two clumps' margins: half the skin
  /// each, raised for a fast clump at each rebuild to what it covers in 50 steps
  /// (at most two skins).
  double skin = 0.0;
  /// Initial overlaps deeper than this fraction of the smaller radius are refused.
  double max_initial_overlap = 0.01;
  /// Refuse time steps above this fraction of the single-contact stability limit.
  double max_time_step_fraction = 1.0;
  /// Warn above this fraction: many simultaneous contacts stiffen an element.
  double warn_time_step_fraction = 0.5;
  int threads = 0;  // 0: all hardware threads
};

}  // namespace regolith
