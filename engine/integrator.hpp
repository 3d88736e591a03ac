// Time integration of rigid clumps: velocity Verlet for translation; for
// rotation, half kicks of the world-frame angular momentum by the torque around
// a torque-free rotation solved by the implicit midpoint rule on Euler's
// equations in the principal body frame. The midpoint rule keeps both quadratic
// invariants of free rotation (|L| and the kinetic energy) to the iteration
// tolerance, and the matching Cayley rotation keeps the world-frame angular
// momentum exact, so a free asymmetric body neither drifts nor gains energy.
#pragma once

#include "engine/clump_store.hpp"
#include "engine/element_store.hpp"
#include "engine/parallel.hpp"
#include "engine/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace regolith {

/// A sphere (or any body with equal principal moments): R I R^T = I 1, so the
/// world-frame angular velocity needs no rotation to and from the body frame.
inline bool isotropic(const Vec3& inertia) { return inertia.x() == inertia.z(); }

/// (w, x, y, z) normalised by one reciprocal square root and four products
/// rather than four divisions.
inline Quat unit_quaternion(double w, double x, double y, double z) {
  const double scale = 1.0 / std::sqrt(w * w + x * x + y * y + z * z);
  return Quat(w * scale, x * scale, y * scale, z * scale);
}

/// The body rotated by the Cayley map of body_omega * dt (the rotation the
/// midpoint rule implies: angle 2 atan(|w| dt / 2) about w).
inline Quat cayley_step(const Quat& orientation, const Vec3& body_omega, double dt) {
  // The rotation by 2 atan(|w| dt / 2) about w: its quaternion is (1, w dt / 2)
  // normalised, no trigonometry needed.
  // Written out in scalars, as cayley_step_world.
  const Quat& q = orientation;
  const double hx = 0.5 * dt * body_omega.x(), hy = 0.5 * dt * body_omega.y(), hz = 0.5 * dt * body_omega.z();
  const double w = q.w() - (q.x() * hx + q.y() * hy + q.z() * hz);
  const double x = q.x() + q.w() * hx + (q.y() * hz - q.z() * hy);
  const double y = q.y() + q.w() * hy + (q.z() * hx - q.x() * hz);
  const double z = q.z() + q.w() * hz + (q.x() * hy - q.y() * hx);
  return unit_quaternion(w, x, y, z);
}

/// The same rotation for a world-frame angular velocity, applied from the left:
/// q (1, R^T w dt / 2) = (1, w dt / 2) q for a unit q, so an isotropic body's
/// step needs no rotation of w into its frame. Written out in scalars: Eigen's
/// product and normalisation pass the quaternion through the stack in pieces,
/// and the loads that follow wait on those stores.
inline Quat cayley_step_world(const Quat& q, const Vec3& omega, double dt) {
  const double hx = 0.5 * dt * omega.x(), hy = 0.5 * dt * omega.y(), hz = 0.5 * dt * omega.z();
  const double w = q.w() - (hx * q.x() + hy * q.y() + hz * q.z());
  const double x = q.x() + hx * q.w() + (hy * q.z() - hz * q.y());
  const double y = q.y() + hy * q.w() + (hz * q.x() - hx * q.z());
  const double z = q.z() + hz * q.w() + (hx * q.y() - hy * q.x());
  return unit_quaternion(w, x, y, z);
}

/// Torque-free rotation over dt: updates q and the body-frame angular momentum,
/// given the reciprocals of the principal moments.
void rotate_free(Quat& orientation, Vec3& body_angular_momentum, const Vec3& inverse_inertia, double dt);

/// A body's angular momentum in its principal frame, I R^T omega, given r = R(q).
inline Xyz body_angular_momentum(const RotationMatrix& r, const Xyz& inertia, const Xyz& omega) {
  return inertia.times_each(r.transpose_times(omega));
}

/// The world-frame angular velocity R I^-1 L of a body-frame angular momentum,
/// given I^-1, the reciprocals of the principal moments.
inline Xyz world_angular_velocity(const RotationMatrix& r, const Xyz& inverse_inertia, const Xyz& body_l) {
  return r * body_l.times_each(inverse_inertia);
}

/// The angular half kick of a body with unequal principal moments, given
/// r = R(q): L += T h, returned as the new world-frame angular velocity. As
/// omega += J^-1 T h with J^-1 = R I^-1 R^T: two rotations of a vector instead
/// of four for taking omega to L and back.
inline Xyz kicked_angular_velocity(const RotationMatrix& r, const Xyz& inverse_inertia, const Xyz& omega,
                                   const Xyz& torque, double h) {
  return omega + world_angular_velocity(r, inverse_inertia, r.transpose_times(torque * h));
}

/// The same for clump c, written to its angular velocity and returned.
inline Xyz kick_angular_velocity(ClumpStore& clumps, std::size_t c, const RotationMatrix& r, double h) {
  const Xyz omega = kicked_angular_velocity(r, Xyz::of(clumps.inverse_inertia[c]), Xyz::of(clumps.angular_velocity[c]),
                                            Xyz::of(clumps.torque[c]), h);
  omega.store(clumps.angular_velocity[c]);
  return omega;
}

/// One clump's half kick: v += (F/m + g) h, L += T h (nothing for a fixed clump).
inline void half_kick_clump(ClumpStore& clumps, std::size_t c, const Vec3& gravity, double h) {
  if (clumps.fixed[c]) return;
  clumps.velocity[c] += (clumps.force[c] / clumps.mass[c] + gravity) * h;
  const Vec3& inertia = clumps.inertia[c];
  if (isotropic(inertia)) {
    clumps.angular_velocity[c] += clumps.torque[c] * (h / inertia.x());
    return;
  }
  kick_angular_velocity(clumps, c, RotationMatrix::of(clumps.orientation[c]), h);
}

/// The free rotation over dt of a body with unequal principal moments and
/// world-frame angular velocity omega, given r0 = R(q); returns R of the new
/// orientation.
inline RotationMatrix drift_rotation(ClumpStore& clumps, std::size_t c, const RotationMatrix& r0, const Xyz& omega,
                                     double dt) {
  Vec3 body_l = body_angular_momentum(r0, Xyz::of(clumps.inertia[c]), omega).vec();
  rotate_free(clumps.orientation[c], body_l, clumps.inverse_inertia[c], dt);
  const RotationMatrix r1 = RotationMatrix::of(clumps.orientation[c]);
  world_angular_velocity(r1, Xyz::of(clumps.inverse_inertia[c]), Xyz::of(body_l)).store(clumps.angular_velocity[c]);
  return r1;
}

/// One clump's drift: x += v dt and the free rotation over dt (nothing for a fixed clump).
inline void drift_clump(ClumpStore& clumps, std::size_t c, double dt) {
  if (clumps.fixed[c]) return;
  clumps.position[c] += clumps.velocity[c] * dt;
  const Vec3& inertia = clumps.inertia[c];
  if (isotropic(inertia)) {  // free rotation at constant angular velocity
    clumps.orientation[c] = cayley_step_world(clumps.orientation[c], clumps.angular_velocity[c], dt);
    return;
  }
  drift_rotation(clumps, c, RotationMatrix::of(clumps.orientation[c]), Xyz::of(clumps.angular_velocity[c]), dt);
}

/// Whether the store keeps element records (one per element).
inline bool keeps_records(const ElementStore& elements) { return elements.record.size() == elements.position.size(); }

/// Whether clump c is a single sphere centred on its centre of mass: no force
/// or motion depends on its orientation (its element sits at its centre, its
/// moments are equal, and a sphere's contacts see only its centre, radius,
/// velocity and angular velocity), so the step leaves that orientation as it
/// was set; Simulation's kinetic energy and angular momentum of a body with
/// equal moments do without it. Turning it was 3-5 of B1's 100-110 ns per
/// element-step (docs/benchmark-history.md, twenty-seventh round).
inline bool centred_sphere(std::uint32_t element_count, const Vec3& first_body_offset) {
  return element_count == 1 && first_body_offset.isZero();
}
inline bool centred_sphere(const ClumpStore& clumps, std::size_t c, const ElementStore& elements) {
  return centred_sphere(clumps.element_count[c], elements.body_offset[clumps.first_element[c]]);
}

/// Element e's record (ElementRecord) from its centre and its clump c.
inline void write_element_record(ElementStore& elements, std::size_t e, const ClumpStore& clumps, std::size_t c) {
  const Vec3& x = elements.position[e];
  const Vec3& v = clumps.velocity[c];
  const Vec3& w = clumps.angular_velocity[c];
  const Vec3 arm = x - clumps.position[c];
  elements.record[e] = {x.x(),   x.y(),   x.z(),  elements.radius[e], v.x(), v.y(), v.z(), w.x(), w.y(), w.z(),
                        arm.x(), arm.y(), arm.z()};
}

/// One clump's element positions, x = X + R b with r = R(q); returns the largest
/// squared distance of its elements from `reference` (the positions at the last rebuild).
inline double place_clump_elements(const ClumpStore& clumps, std::size_t c, const RotationMatrix& r,
                                   ElementStore& elements, std::span<const Vec3> reference) {
  double moved = 0.0;
  const ElementId first = clumps.first_element[c];
  const ElementId last = first + clumps.element_count[c];
  const Xyz centre = Xyz::of(clumps.position[c]);
  // Raw pointers and the new position kept in registers: through the vectors,
  // the compiler reloads the array and the position just stored at every
  // element, for fear the stores alias them.
  Vec3* const position = elements.position.data();
  const Vec3* const offset = elements.body_offset.data();
  for (ElementId e = first; e < last; ++e) {
    const Xyz x = centre + r * Xyz::of(offset[e]);
    x.store(position[e]);
    moved = std::max(moved, (x - Xyz::of(reference[e])).squared_norm());
  }
  if (keeps_records(elements))
    for (ElementId e = first; e < last; ++e) write_element_record(elements, e, clumps, c);
  return moved;
}

/// The same, computing R(q) unless the clump is a centred sphere.
inline double place_clump_elements(const ClumpStore& clumps, std::size_t c, ElementStore& elements,
                                   std::span<const Vec3> reference) {
  const ElementId first = clumps.first_element[c];
  if (centred_sphere(clumps, c, elements)) {
    elements.position[first] = clumps.position[c];
    if (keeps_records(elements)) write_element_record(elements, first, clumps, c);
    return (elements.position[first] - reference[first]).squaredNorm();
  }
  return place_clump_elements(clumps, c, RotationMatrix::of(clumps.orientation[c]), elements, reference);
}

/// The half kick and the translation of a body with unequal moments that is not
/// fixed, the start of kick_drift_place_clump; returns R(q) and the kicked
/// angular velocity (also written to the clump).
inline RotationMatrix kick_and_move_clump(ClumpStore& clumps, std::size_t c, const Vec3& gravity, double h, double dt,
                                          Xyz& omega) {
  clumps.velocity[c] += (clumps.force[c] / clumps.mass[c] + gravity) * h;
  const RotationMatrix r0 = RotationMatrix::of(clumps.orientation[c]);
  omega = kick_angular_velocity(clumps, c, r0, h);
  clumps.position[c] += clumps.velocity[c] * dt;
  return r0;
}

/// Half kick, drift and placement of one clump: the arithmetic of
/// half_kick_clump, drift_clump and place_clump_elements in turn, with R(q)
/// computed twice instead of four times for a body with unequal moments.
inline double kick_drift_place_clump(ClumpStore& clumps, std::size_t c, ElementStore& elements, const Vec3& gravity,
                                     double h, double dt, std::span<const Vec3> reference) {
  if (clumps.fixed[c] || isotropic(clumps.inertia[c])) {
    half_kick_clump(clumps, c, gravity, h);
    if (!centred_sphere(clumps, c, elements))
      drift_clump(clumps, c, dt);
    else if (!clumps.fixed[c])
      clumps.position[c] += clumps.velocity[c] * dt;
    return place_clump_elements(clumps, c, elements, reference);
  }
  Xyz omega{};
  const RotationMatrix r0 = kick_and_move_clump(clumps, c, gravity, h, dt, omega);
  const RotationMatrix r1 = drift_rotation(clumps, c, r0, omega, dt);
  return place_clump_elements(clumps, c, r1, elements, reference);
}

/// Element positions from their clumps: x = X + R b; and their records.
void place_elements(const Executor& exec, const ClumpStore& clumps, ElementStore& elements);
/// Every element's record from the elements' and clumps' state as it is.
void fill_element_records(const Executor& exec, const ClumpStore& clumps, ElementStore& elements);

/// How stale the contact list may be, from each clump's largest displacement d
/// of an element since the last rebuild and its margin m (its share of the
/// skin): the two largest d - m, and the largest d - 2 m. Two clumps have closed
/// their gap by at most d_a + d_b, so the list holds every pair that can touch
/// while pair_first + pair_second < 0; each element has moved less than twice
/// its clump's margin while wall < 0. `beyond` is how far the furthest clump
/// centre lies outside the drift limits (>= 0: outside).
struct ListStaleness {
  double pair_first = -std::numeric_limits<double>::infinity();
  double pair_second = -std::numeric_limits<double>::infinity();
  double wall = -std::numeric_limits<double>::infinity();
  double beyond = -std::numeric_limits<double>::infinity();
  /// Exact in any association and order: only max and min.
  static ListStaleness merge(const ListStaleness& a, const ListStaleness& b) {
    return {std::max(a.pair_first, b.pair_first),
            std::max(std::min(a.pair_first, b.pair_first), std::max(a.pair_second, b.pair_second)),
            std::max(a.wall, b.wall), std::max(a.beyond, b.beyond)};
  }
};

/// A box around the periodic box, many periods wider along its periodic axes
/// and unbounded along the others: how far stored (unwrapped) clump centres may
/// drift before they are wrapped back.
struct DriftLimits {
  Vec3 lo = Vec3::Constant(-std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(std::numeric_limits<double>::infinity());
};

/// The first half of a step fused in one pass over clumps: half kick by h, drift
/// by dt, element placement; measured against `reference` (the element
/// positions at the last rebuild), the clumps' margins and the drift limits.
ListStaleness kick_drift_place(const Executor& exec, ClumpStore& clumps, ElementStore& elements, const Vec3& gravity,
                               double h, double dt, std::span<const Vec3> reference, std::span<const double> margin,
                               const DriftLimits& limits = {});

}  // namespace regolith
