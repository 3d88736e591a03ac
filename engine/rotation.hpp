// Rotation matrices R(q) and the vectors they act on, held in plain scalars for
// the integrator's loops over clumps and elements. GCC builds an Eigen matrix
// or vector made of scalars in memory, one coefficient at a time, and the
// packet loads that read it back wait on stores they cannot be forwarded from:
// two such loads held 8.5% of the kick-drift pass's samples each, and one 28%
// of the closing half kick's (docs/benchmark-history.md, sixteenth round). Nine or
// three named doubles stay in registers. The arithmetic, and its order, is
// exactly Eigen's (Quaternion::toRotationMatrix, and the products of a 3x3
// matrix and of its transpose with a vector, in builds with two-double packets,
// as every regolith build), so the bits are the same;
// tests/test_rotation_matrix.cpp checks that against Eigen.
#pragma once

#include "engine/types.hpp"

namespace regolith {

/// Three coordinates that stay in registers; read from and written to Eigen
/// vectors one coefficient at a time.
struct Xyz {
  double x, y, z;

  static Xyz of(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
  void store(Vec3& out) const {
    out.x() = x;
    out.y() = y;
    out.z() = z;
  }
  Vec3 vec() const { return {x, y, z}; }

  friend Xyz operator+(const Xyz& a, const Xyz& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Xyz operator-(const Xyz& a, const Xyz& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Xyz operator*(const Xyz& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
  /// Coefficient by coefficient, as Eigen's cwiseProduct.
  Xyz times_each(const Xyz& b) const { return {x * b.x, y * b.y, z * b.z}; }
  /// As Eigen's squaredNorm of a 3-vector: the first two squares, then the third.
  double squared_norm() const { return (x * x + y * y) + z * z; }
};

struct RotationMatrix {
  double xx, xy, xz;  // first row
  double yx, yy, yz;
  double zx, zy, zz;

  /// R(q) for a unit quaternion q, as Quaternion::toRotationMatrix.
  static RotationMatrix of(const Quat& q) {
    const double tx = 2.0 * q.x(), ty = 2.0 * q.y(), tz = 2.0 * q.z();
    const double twx = tx * q.w(), twy = ty * q.w(), twz = tz * q.w();
    const double txx = tx * q.x(), txy = ty * q.x(), txz = tz * q.x();
    const double tyy = ty * q.y(), tyz = tz * q.y(), tzz = tz * q.z();
    return {1.0 - (tyy + tzz), txy - twz,         txz + twy,  //
            txy + twz,         1.0 - (txx + tzz), tyz - twx,  //
            txz - twy,         tyz + twx,         1.0 - (txx + tyy)};
  }

  /// R v. Eigen sums the first two rows left to right (as one packet of two)
  /// and the third, a lone scalar row, as its first term plus the sum of the
  /// other two.
  Xyz operator*(const Xyz& v) const {
    return {(xx * v.x + xy * v.y) + xz * v.z, (yx * v.x + yy * v.y) + yz * v.z, zx * v.x + (zy * v.y + zz * v.z)};
  }

  /// R^T v, each row of the transpose summed left to right.
  Xyz transpose_times(const Xyz& v) const {
    return {(xx * v.x + yx * v.y) + zx * v.z, (xy * v.x + yy * v.y) + zy * v.z, (xz * v.x + yz * v.y) + zz * v.z};
  }
};

}  // namespace regolith
