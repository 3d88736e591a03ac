#include "engine/integrator.hpp"

#include <cmath>

namespace regolith {

namespace {

// A sphere (or any body with equal principal moments): R I R^T = I 1, so the
// world-frame angular velocity needs no rotation to and from the body frame.
bool isotropic(const Vec3& inertia) { return inertia.x() == inertia.z(); }

}  // namespace

void half_kick(const Executor& exec, ClumpStore& clumps, const Vec3& gravity, double h) {
  exec.for_each(clumps.size(), 1024, [&](std::size_t c) {
    if (clumps.fixed[c]) return;
    clumps.velocity[c] += (clumps.force[c] / clumps.mass[c] + gravity) * h;
    const Vec3& inertia = clumps.inertia[c];
    if (isotropic(inertia)) {
      clumps.angular_velocity[c] += clumps.torque[c] * (h / inertia.x());
      return;
    }
    const Mat3 r = clumps.orientation[c].toRotationMatrix();
    const Vec3 body_l = inertia.cwiseProduct(r.transpose() * clumps.angular_velocity[c]);
    const Vec3 l = r * body_l + clumps.torque[c] * h;
    clumps.angular_velocity[c] = r * (r.transpose() * l).cwiseQuotient(inertia);
  });
}

Quat cayley_step(const Quat& orientation, const Vec3& body_omega, double dt) {
  // The rotation by 2 atan(|w| dt / 2) about w: its quaternion is (1, w dt / 2)
  // normalised, no trigonometry needed.
  const Vec3 v = 0.5 * dt * body_omega;
  return (orientation * Quat(1.0, v.x(), v.y(), v.z())).normalized();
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
  exec.for_each(clumps.size(), 1024, [&](std::size_t c) {
    if (clumps.fixed[c]) return;
    clumps.position[c] += clumps.velocity[c] * dt;
    const Vec3& inertia = clumps.inertia[c];
    if (isotropic(inertia)) {  // free rotation at constant angular velocity
      const Vec3 body_omega = clumps.orientation[c].conjugate() * clumps.angular_velocity[c];
      clumps.orientation[c] = cayley_step(clumps.orientation[c], body_omega, dt);
      return;
    }
    const Mat3 r0 = clumps.orientation[c].toRotationMatrix();
    Vec3 body_l = inertia.cwiseProduct(r0.transpose() * clumps.angular_velocity[c]);
    rotate_free(clumps.orientation[c], body_l, inertia, dt);
    clumps.angular_velocity[c] = clumps.orientation[c].toRotationMatrix() * body_l.cwiseQuotient(inertia);
  });
}

void place_elements(const Executor& exec, const ClumpStore& clumps, ElementStore& elements) {
  exec.for_each(clumps.size(), 1024, [&](std::size_t c) {
    const Mat3 r = clumps.orientation[c].toRotationMatrix();
    const ElementId first = clumps.first_element[c];
    for (ElementId e = first; e < first + clumps.element_count[c]; ++e)
      elements.position[e] = clumps.position[c] + r * elements.body_offset[e];
  });
}

}  // namespace regolith
