#include "engine/integrator.hpp"

#include <algorithm>
#include <cmath>

namespace regolith {

void half_kick(const Executor& exec, ClumpStore& clumps, const Vec3& gravity, double h) {
  exec.for_each(clumps.size(), 1024, [&](std::size_t c) { half_kick_clump(clumps, c, gravity, h); });
}

void rotate_free(Quat& orientation, Vec3& body_l, const Vec3& inertia, double dt) {
  // Implicit midpoint: l1 = l0 + dt * (m x I^-1 m), m = (l0 + l1) / 2, by fixed
  // point iteration (a contraction for |omega| dt << 1, as in any stable DEM step).
  const Vec3 l0 = body_l;
  Vec3 l1 = l0;
  const double scale = l0.norm();
  if (scale == 0.0) return;
  Vec3 mid = l0;
  for (int it = 0; it < 50; ++it) {
    mid = 0.5 * (l0 + l1);
    const Vec3 next = l0 + dt * mid.cross(mid.cwiseQuotient(inertia));
    const double change = (next - l1).norm();
    l1 = next;
    if (change <= 1e-15 * scale) break;
  }
  mid = 0.5 * (l0 + l1);
  orientation = cayley_step(orientation, mid.cwiseQuotient(inertia), dt);
  body_l = l1;
}

void drift(const Executor& exec, ClumpStore& clumps, double dt) {
  exec.for_each(clumps.size(), 1024, [&](std::size_t c) { drift_clump(clumps, c, dt); });
}

void place_elements(const Executor& exec, const ClumpStore& clumps, ElementStore& elements) {
  exec.for_each(clumps.size(), 1024, [&](std::size_t c) {
    const Mat3 r = clumps.orientation[c].toRotationMatrix();
    const ElementId first = clumps.first_element[c];
    for (ElementId e = first; e < first + clumps.element_count[c]; ++e)
      elements.position[e] = clumps.position[c] + r * elements.body_offset[e];
  });
}

ListStaleness kick_drift_place(const Executor& exec, ClumpStore& clumps, ElementStore& elements, const Vec3& gravity,
                               double h, double dt, std::span<const Vec3> reference, std::span<const double> margin) {
  return exec.chunked_reduce(
      clumps.size(), ListStaleness{},
      [&](std::size_t c) {
        const double moved = std::sqrt(kick_drift_place_clump(clumps, c, elements, gravity, h, dt, reference));
        return ListStaleness{moved - margin[c], -std::numeric_limits<double>::infinity(), moved - 2.0 * margin[c]};
      },
      // Exact in any association, so small chunks (work for both threads with
      // a few thousand clumps) give the same result as large ones.
      ListStaleness::merge, 256);
}

}  // namespace regolith
