// RotationMatrix and Xyz (engine/rotation.hpp) keep the integrator's rotations
// in scalars, and promise Eigen's arithmetic in Eigen's order, so that the
// engine's results do not change with them. Checked here bit for bit against
// the Eigen expressions the integrator used to write, over random unit
// quaternions and vectors spread over many magnitudes.
#include "engine/rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace regolith::test {
namespace {

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

struct RandomInputs {
  std::mt19937_64 rng{20261220};
  std::normal_distribution<double> normal;
  Quat unit_quaternion() { return Quat(normal(rng), normal(rng), normal(rng), normal(rng)).normalized(); }
  Vec3 vector() { return Vec3(normal(rng), normal(rng), normal(rng)) * std::exp(8.0 * normal(rng)); }
};

constexpr int kSamples = 200000;

TEST(RotationMatrix, IsEigensRotationMatrixBitForBit) {
  RandomInputs in;
  int differing = 0;
  for (int k = 0; k < kSamples; ++k) {
    const Quat q = in.unit_quaternion();
    const Mat3 eigen = q.toRotationMatrix();
    const RotationMatrix r = RotationMatrix::of(q);
    const Mat3 ours = (Mat3() << r.xx, r.xy, r.xz, r.yx, r.yy, r.yz, r.zx, r.zy, r.zz).finished();
    differing += std::memcmp(eigen.data(), ours.data(), sizeof(double) * 9) != 0;
  }
  EXPECT_EQ(differing, 0);
}

TEST(RotationMatrix, ProductsAreEigensBitForBit) {
#ifdef EIGEN_VECTORIZE_FMA
  // A -DREGOLITH_NATIVE=ON build on a machine with FMA: Eigen's own products
  // fuse multiply-adds there, and the scalar products keep the bits of a
  // default build's Eigen instead (the peer cases' state hashes check that).
  GTEST_SKIP() << "Eigen fuses multiply-adds in this build; its products are not the reference here";
#endif
  RandomInputs in;
  int rotated = 0, transposed = 0, placed = 0, kicked = 0;
  for (int k = 0; k < kSamples; ++k) {
    const Quat q = in.unit_quaternion();
    const Mat3 m = q.toRotationMatrix();
    const RotationMatrix r = RotationMatrix::of(q);
    const Vec3 a = in.vector(), b = in.vector(), c = in.vector().cwiseAbs();
    const double h = std::exp(in.normal(in.rng));
    rotated += !same_bits(m * b, (r * Xyz::of(b)).vec());
    transposed += !same_bits(m.transpose() * b, r.transpose_times(Xyz::of(b)).vec());
    // An element's placement and a clump's angular half kick, as the integrator wrote them with Eigen.
    placed += !same_bits(a + m * b, (Xyz::of(a) + r * Xyz::of(b)).vec());
    const Vec3 eigen_kick = a + m * (m.transpose() * (b * h)).cwiseProduct(c);
    kicked += !same_bits(eigen_kick, (Xyz::of(a) + r * r.transpose_times(Xyz::of(b) * h).times_each(Xyz::of(c))).vec());
  }
  EXPECT_EQ(rotated, 0);
  EXPECT_EQ(transposed, 0);
  EXPECT_EQ(placed, 0);
  EXPECT_EQ(kicked, 0);
}

TEST(RotationMatrix, SquaredNormIsEigensBitForBit) {
  RandomInputs in;
  int differing = 0;
  for (int k = 0; k < kSamples; ++k) {
    const Vec3 a = in.vector(), b = in.vector();
    const double eigen = (a - b).squaredNorm();
    const double ours = (Xyz::of(a) - Xyz::of(b)).squared_norm();
    differing += std::memcmp(&eigen, &ours, sizeof(double)) != 0;
  }
  EXPECT_EQ(differing, 0);
}

TEST(RotationMatrix, RotatesAsTheQuaternionDoes) {
  // Not only Eigen's bits but a rotation: R v = q v q*, and R^T undoes R.
  RandomInputs in;
  for (int k = 0; k < 1000; ++k) {
    const Quat q = in.unit_quaternion();
    const Vec3 v = in.vector();
    const RotationMatrix r = RotationMatrix::of(q);
    EXPECT_LE(((r * Xyz::of(v)).vec() - q * v).norm(), 1e-15 * v.norm() * 4);
    EXPECT_LE((r.transpose_times(r * Xyz::of(v)).vec() - v).norm(), 1e-15 * v.norm() * 4);
  }
}

}  // namespace
}  // namespace regolith::test
