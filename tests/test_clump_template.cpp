// Mass properties of clump templates against closed forms: a sphere, two
// separate spheres (parallel-axis theorem), two overlapping spheres (union =
// two balls minus the lens), and a template from a given inertia tensor.
#include "support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace regolith::test {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ClumpTemplate, SphereHasMassRhoVolumeAndTwoFifthsMR2) {
  const double r = 2.5e-5;
  const double m = kDensity * 4.0 / 3.0 * kPi * r * r * r;
  for (const ClumpTemplate& t :
       {ClumpTemplate::sphere(r, kDensity), ClumpTemplate::from_spheres(std::array<Vec3, 1>{Vec3(1e-4, -2e-4, 3e-4)},
                                                                        std::array<double, 1>{r}, kDensity)}) {
    EXPECT_LT(relative_error(t.mass, m), 1e-14);
    for (int k = 0; k < 3; ++k) EXPECT_LT(relative_error(t.inertia[k], 0.4 * m * r * r), 1e-12);
    ASSERT_EQ(t.size(), 1u);
    EXPECT_LT(t.offsets[0].norm(), 1e-18);
    EXPECT_EQ(t.radii[0], r);
    EXPECT_LT(relative_error(t.bounding_radius(), r), 1e-12);
  }
}

TEST(ClumpTemplate, TwoSeparateSpheresFollowParallelAxisTheorem) {
  const double r1 = 1.0e-4;
  const double r2 = 0.6e-4;
  const double dist = 2.1e-4;  // apart: r1 + r2 = 1.6e-4
  const Vec3 axis = Vec3(1.0, -2.0, 0.5).normalized();
  const Vec3 c1(3e-4, 1e-4, -2e-4);
  const Vec3 c2 = c1 + dist * axis;
  const ClumpTemplate t =
      ClumpTemplate::from_spheres(std::array<Vec3, 2>{c1, c2}, std::array<double, 2>{r1, r2}, kDensity);
  const double m1 = sphere_mass(r1);
  const double m2 = sphere_mass(r2);
  const double m = m1 + m2;
  const double axial = 0.4 * (m1 * r1 * r1 + m2 * r2 * r2);
  const double perpendicular = axial + m1 * m2 / m * dist * dist;
  EXPECT_LT(relative_error(t.mass, m), 1e-14);
  EXPECT_LT(relative_error(t.inertia[0], axial), 1e-9);
  EXPECT_LT(relative_error(t.inertia[1], perpendicular), 1e-9);
  EXPECT_LT(relative_error(t.inertia[2], perpendicular), 1e-9);
  const Vec3 com = (m1 * c1 + m2 * c2) / m;
  EXPECT_LT((t.centre_of_mass_input - com).norm(), 1e-15);
  // Body frame: origin at the centre of mass, axis 0 (smallest moment) along the line of centres.
  ASSERT_EQ(t.size(), 2u);
  EXPECT_LT(std::abs(std::abs(t.offsets[0].x()) - m2 / m * dist), 1e-15);
  EXPECT_LT(std::abs(std::abs(t.offsets[1].x()) - m1 / m * dist), 1e-15);
  EXPECT_LT(std::hypot(t.offsets[0].y(), t.offsets[0].z()), 1e-15);
  EXPECT_LT((m1 * t.offsets[0] + m2 * t.offsets[1]).norm() / m, 1e-18);
  for (int k = 0; k < 2; ++k) EXPECT_LT((t.input_to_body * ((k == 0 ? c1 : c2) - com) - t.offsets[k]).norm(), 1e-15);
  EXPECT_LT(relative_error(t.bounding_radius(), std::max(m2 / m * dist + r1, m1 / m * dist + r2)), 1e-12);
}

// Two equal balls of radius r, centres d apart (d < 2r), overlap in a lens of
// volume pi (4r + d)(2r - d)^2 / 12; the union's mass is rho (2 V_ball - V_lens).
TEST(ClumpTemplate, OverlappingEqualSpheresMatchLensCorrectedUnionVolume) {
  const double r = 1.0e-4;
  for (double d : {0.5 * r, 1.0 * r, 1.5 * r}) {
    SCOPED_TRACE("d/r = " + std::to_string(d / r));
    const Vec3 c1(0.0, 0.0, 0.0);
    const Vec3 c2 = d * Vec3(0.0, 0.6, 0.8);
    const ClumpTemplate t =
        ClumpTemplate::from_spheres(std::array<Vec3, 2>{c1, c2}, std::array<double, 2>{r, r}, kDensity);
    const double lens = kPi * (4.0 * r + d) * (2.0 * r - d) * (2.0 * r - d) / 12.0;
    const double union_volume = 2.0 * sphere_volume(r) - lens;
    EXPECT_LT(relative_error(t.mass, kDensity * union_volume), 0.005)
        << "mass " << t.mass << ", union " << kDensity * union_volume << ", naive sum " << 2 * sphere_mass(r);
    std::printf("d/r = %.2f: union mass error %.2e (naive sum would be off by %.2e)\n", d / r,
                relative_error(t.mass, kDensity * union_volume),
                relative_error(2 * sphere_mass(r), kDensity * union_volume));
    // Symmetry: the centre of mass is the midpoint, the symmetry axis is the smallest moment's.
    EXPECT_LT((t.centre_of_mass_input - 0.5 * (c1 + c2)).norm(), 1e-3 * r);
    EXPECT_LT(std::abs(std::abs(t.offsets[0].x()) - 0.5 * d), 1e-3 * r);
    EXPECT_LT(std::hypot(t.offsets[0].y(), t.offsets[0].z()), 1e-3 * r);
    EXPECT_LT(t.inertia[0], t.inertia[1]);
    EXPECT_LT(relative_error(t.inertia[1], t.inertia[2]), 0.01);
  }
}

TEST(ClumpTemplate, FromMassPropertiesFindsPrincipalFrame) {
  const Quat rot(Eigen::AngleAxisd(0.9, Vec3(0.3, -1.0, 2.0).normalized()));
  const Vec3 moments(1.0e-15, 2.0e-15, 3.5e-15);
  const Mat3 tensor = rot.toRotationMatrix() * moments.asDiagonal() * rot.toRotationMatrix().transpose();
  const Vec3 com(1e-4, 2e-4, -1e-4);
  const std::vector<Vec3> centres{com + Vec3(1e-4, 0.0, 0.0), com + Vec3(0.0, -1e-4, 5e-5)};
  const std::vector<double> radii{6e-5, 5e-5};
  const ClumpTemplate t = ClumpTemplate::from_mass_properties(centres, radii, 2.0e-9, com, tensor);
  EXPECT_EQ(t.mass, 2.0e-9);
  for (int k = 0; k < 3; ++k) EXPECT_LT(relative_error(t.inertia[k], moments[k]), 1e-12);
  const Mat3 q = t.input_to_body.toRotationMatrix();
  EXPECT_LT((q.transpose() * t.inertia.asDiagonal() * q - tensor).norm(), 1e-12 * moments.maxCoeff());
  EXPECT_NEAR(q.determinant(), 1.0, 1e-12);
  for (std::size_t k = 0; k < centres.size(); ++k) EXPECT_LT((t.offsets[k] - q * (centres[k] - com)).norm(), 1e-18);
}

TEST(ClumpTemplate, BadInputIsRefused) {
  EXPECT_THROW(ClumpTemplate::sphere(-1e-4, kDensity), std::invalid_argument);
  EXPECT_THROW(ClumpTemplate::sphere(1e-4, 0.0), std::invalid_argument);
  EXPECT_THROW(ClumpTemplate::from_spheres(std::vector<Vec3>{}, std::vector<double>{}, kDensity),
               std::invalid_argument);
  EXPECT_THROW(ClumpTemplate::from_spheres(std::vector<Vec3>{Vec3::Zero()}, std::vector<double>{1e-4, 2e-4}, kDensity),
               std::invalid_argument);
  const Mat3 not_positive = Vec3(1e-15, -1e-15, 1e-15).asDiagonal();
  EXPECT_THROW(ClumpTemplate::from_mass_properties(std::vector<Vec3>{Vec3::Zero()}, std::vector<double>{1e-4}, 1e-9,
                                                   Vec3::Zero(), not_positive),
               std::invalid_argument);
}

}  // namespace
}  // namespace regolith::test
