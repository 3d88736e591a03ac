#include "engine/integrator.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace regolith {

namespace {

/// Clumps whose torque-free rotations kick_drift_place solves side by side.
constexpr std::size_t kRotationLanes = 4;

/// rotate_free for up to kRotationLanes bodies at once, each lane with exactly
/// the arithmetic and the stopping rule of the one-body iteration: the lanes'
/// fixed-point chains (a division, a cross product and a square root per
/// iteration, each waiting on the last) are independent, so the core overlaps
/// them instead of waiting on one.
void rotate_free_lanes(std::size_t lanes, std::array<Quat*, kRotationLanes> orientation,
                       std::array<Vec3, kRotationLanes>& body_l,
                       const std::array<Vec3, kRotationLanes>& inverse_inertia, double dt) {
  // Implicit midpoint: l1 = l0 + dt * (m x I^-1 m), m = (l0 + l1) / 2, by fixed
  // point iteration (a contraction for |omega| dt << 1, as in any stable DEM step).
  std::array<Vec3, kRotationLanes> l0, l1;
  std::array<double, kRotationLanes> l0_norm2{}, tolerance2{};
  std::array<bool, kRotationLanes> iterating{};
  bool any = false;
  for (std::size_t k = 0; k < lanes; ++k) {
    l0[k] = body_l[k];
    l1[k] = l0[k];
    l0_norm2[k] = l0[k].squaredNorm();
    tolerance2[k] = 1e-30 * l0_norm2[k];  // |change| <= 1e-15 |l0|, squared
    iterating[k] = l0_norm2[k] != 0.0;
    any = any || iterating[k];
  }
  for (int it = 0; it < 50 && any; ++it) {
    any = false;
    for (std::size_t k = 0; k < lanes; ++k) {
      if (!iterating[k]) continue;
      const Vec3 mid = 0.5 * (l0[k] + l1[k]);
      const Vec3 next = l0[k] + dt * mid.cross(mid.cwiseProduct(inverse_inertia[k]));
      const double change2 = (next - l1[k]).squaredNorm();
      l1[k] = next;
      iterating[k] = !(change2 <= tolerance2[k]);  // NaN iterates on, as one body does
      any = any || iterating[k];
    }
  }
  for (std::size_t k = 0; k < lanes; ++k) {
    if (l0_norm2[k] == 0.0) continue;
    const Vec3 mid = 0.5 * (l0[k] + l1[k]);
    *orientation[k] = cayley_step(*orientation[k], mid.cwiseProduct(inverse_inertia[k]), dt);
    body_l[k] = l1[k];
  }
}

}  // namespace

void rotate_free(Quat& orientation, Vec3& body_l, const Vec3& inverse_inertia, double dt) {
  std::array<Vec3, kRotationLanes> l{body_l};
  rotate_free_lanes(1, {&orientation}, l, {inverse_inertia}, dt);
  body_l = l[0];
}

void place_elements(const Executor& exec, const ClumpStore& clumps, ElementStore& elements) {
  exec.for_each(clumps.size(), 1024, [&](std::size_t c) {
    const RotationMatrix r = RotationMatrix::of(clumps.orientation[c]);
    const Xyz centre = Xyz::of(clumps.position[c]);
    const ElementId first = clumps.first_element[c];
    const ElementId last = first + clumps.element_count[c];
    for (ElementId e = first; e < last; ++e)
      (centre + r * Xyz::of(elements.body_offset[e])).store(elements.position[e]);
    if (keeps_records(elements))
      for (ElementId e = first; e < last; ++e) write_element_record(elements, e, clumps, c);
  });
}

void fill_element_records(const Executor& exec, const ClumpStore& clumps, ElementStore& elements) {
  if (!keeps_records(elements)) return;
  exec.for_each(elements.size(), 4096,
                [&](std::size_t e) { write_element_record(elements, e, clumps, elements.owner[e]); });
}

namespace {

/// The arrays a centred sphere's kick, drift and placement touch, read once per
/// call: through the stores' vectors the compiler reloads every array's
/// address at every clump (a store of a byte may alias anything) and works out
/// twice per clump whether the elements keep records.
struct SphereArrays {
  Vec3* position;
  Vec3* velocity;
  Vec3* angular_velocity;
  const Vec3* force;
  const Vec3* torque;
  const double* mass;
  const Vec3* inertia;
  const std::uint8_t* fixed;
  const ElementId* first_element;
  const std::uint32_t* element_count;
  const Vec3* body_offset;
  Vec3* element_position;
  const double* radius;
  ElementRecord* record;  // null where the elements keep none
  const Vec3* reference;

  SphereArrays(ClumpStore& c, ElementStore& e, std::span<const Vec3> ref)
      : position(c.position.data()),
        velocity(c.velocity.data()),
        angular_velocity(c.angular_velocity.data()),
        force(c.force.data()),
        torque(c.torque.data()),
        mass(c.mass.data()),
        inertia(c.inertia.data()),
        fixed(c.fixed.data()),
        first_element(c.first_element.data()),
        element_count(c.element_count.data()),
        body_offset(e.body_offset.data()),
        element_position(e.position.data()),
        radius(e.radius.data()),
        record(keeps_records(e) ? e.record.data() : nullptr),
        reference(ref.data()) {}
};

/// kick_drift_place_clump for a free centred sphere, with the same operations
/// in the same order (so the same bits); false, and nothing done, for any other clump.
inline bool kick_drift_place_sphere(const SphereArrays& a, std::size_t c, const Vec3& gravity, double h, double dt,
                                    double& moved2) {
  const ElementId e = a.first_element[c];
  if (a.fixed[c] || !centred_sphere(a.element_count[c], a.body_offset[e]) || !isotropic(a.inertia[c])) return false;
  const Vec3 v = a.velocity[c] + (a.force[c] / a.mass[c] + gravity) * h;
  const Vec3 w = a.angular_velocity[c] + a.torque[c] * (h / a.inertia[c].x());
  const Vec3 x = a.position[c] + v * dt;
  a.velocity[c] = v;
  a.angular_velocity[c] = w;
  a.position[c] = x;
  a.element_position[e] = x;
  if (a.record != nullptr) {
    const Vec3 arm = x - x;  // the element's centre minus the clump's
    a.record[e] = {x.x(), x.y(), x.z(), a.radius[e], v.x(),   v.y(),  v.z(),
                   w.x(), w.y(), w.z(), arm.x(),     arm.y(), arm.z()};
  }
  moved2 = (x - a.reference[e]).squaredNorm();
  return true;
}

}  // namespace

ListStaleness kick_drift_place(const Executor& exec, ClumpStore& clumps, ElementStore& elements, const Vec3& gravity,
                               double h, double dt, std::span<const Vec3> reference, std::span<const double> margin,
                               const DriftLimits& limits) {
  const std::size_t n = clumps.size();
  const auto staleness = [&](std::size_t c, double moved2) {
    const double moved = std::sqrt(moved2);
    const Vec3& x = clumps.position[c];
    return ListStaleness{moved - margin[c], -std::numeric_limits<double>::infinity(), moved - 2.0 * margin[c],
                         std::max((limits.lo - x).maxCoeff(), (x - limits.hi).maxCoeff())};
  };
  const SphereArrays spheres(clumps, elements, reference);
  // Terms are groups of kRotationLanes clumps: the free rotations of a group's
  // bodies with unequal moments are solved side by side, with the arithmetic of
  // kick_drift_place_clump for each.
  return exec.chunked_reduce(
      (n + kRotationLanes - 1) / kRotationLanes, ListStaleness{},
      [&](std::size_t group) {
        const std::size_t begin = group * kRotationLanes;
        const std::size_t end = std::min(n, begin + kRotationLanes);
        ListStaleness out{};
        std::array<std::size_t, kRotationLanes> rotating{};
        std::array<Quat*, kRotationLanes> orientation{};
        std::array<Vec3, kRotationLanes> body_l, inverse_inertia;
        std::size_t lanes = 0;
        for (std::size_t c = begin; c < end; ++c) {
          double sphere_moved2 = 0.0;
          if (kick_drift_place_sphere(spheres, c, gravity, h, dt, sphere_moved2)) {
            out = ListStaleness::merge(out, staleness(c, sphere_moved2));
            continue;
          }
          if (clumps.fixed[c] || isotropic(clumps.inertia[c])) {
            out = ListStaleness::merge(
                out, staleness(c, kick_drift_place_clump(clumps, c, elements, gravity, h, dt, reference)));
            continue;
          }
          Xyz omega{};
          const RotationMatrix r0 = kick_and_move_clump(clumps, c, gravity, h, dt, omega);
          rotating[lanes] = c;
          orientation[lanes] = &clumps.orientation[c];
          inverse_inertia[lanes] = clumps.inverse_inertia[c];
          body_l[lanes] = body_angular_momentum(r0, Xyz::of(clumps.inertia[c]), omega).vec();
          ++lanes;
        }
        rotate_free_lanes(lanes, orientation, body_l, inverse_inertia, dt);
        for (std::size_t k = 0; k < lanes; ++k) {
          const std::size_t c = rotating[k];
          const RotationMatrix r1 = RotationMatrix::of(clumps.orientation[c]);
          world_angular_velocity(r1, Xyz::of(inverse_inertia[k]), Xyz::of(body_l[k])).store(clumps.angular_velocity[c]);
          out = ListStaleness::merge(out, staleness(c, place_clump_elements(clumps, c, r1, elements, reference)));
        }
        return out;
      },
      // Exact in any association, so small chunks (work for both threads with
      // a few thousand clumps) give the same result as large ones.
      ListStaleness::merge, 256 / kRotationLanes);
}

}  // namespace regolith
