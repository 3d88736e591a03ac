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

namespace regolith {

/// v += (F/m + g) h, L += T h, for every clump that is not fixed.
void half_kick(const Executor& exec, ClumpStore& clumps, const Vec3& gravity, double h);

/// x += v dt and the free rotation over dt, for every clump that is not fixed.
void drift(const Executor& exec, ClumpStore& clumps, double dt);

/// The body rotated by the Cayley map of body_omega * dt (the rotation the
/// midpoint rule implies: angle 2 atan(|w| dt / 2) about w).
Quat cayley_step(const Quat& orientation, const Vec3& body_omega, double dt);

/// Torque-free rotation over dt: updates q and the body-frame angular momentum.
void rotate_free(Quat& orientation, Vec3& body_angular_momentum, const Vec3& inertia, double dt);

/// Element positions from their clumps: x = X + R b.
void place_elements(const Executor& exec, const ClumpStore& clumps, ElementStore& elements);

}  // namespace regolith
