// Where a simulation's wall time goes, by part of the step, as LAMMPS prints its
// "MPI task timing breakdown": the half kick, drift and placement; contact-list
// rebuilds; the pair pass; and the end of the step (wall contacts, the sums to
// elements and clumps, the closing half kick). Wall time, not state: a restored
// checkpoint starts the counts again, and they never enter a result's bits.
#pragma once

#include <cstdint>

namespace regolith {

struct StepTimings {
  double integrate = 0.0;  // s: half kick, drift, element placement, staleness check
  double rebuild = 0.0;    // s: contact list and wall slots
  double pairs = 0.0;      // s: the pair pass
  double finish = 0.0;     // s: wall contacts, sums, closing half kick
  std::uint64_t steps = 0;

  double total() const { return integrate + rebuild + pairs + finish; }
  StepTimings operator-(const StepTimings& o) const {
    return {integrate - o.integrate, rebuild - o.rebuild, pairs - o.pairs, finish - o.finish, steps - o.steps};
  }
};

}  // namespace regolith
