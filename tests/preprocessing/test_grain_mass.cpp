// Mass properties from voxels against analytical results: a voxelised box
// (exact: the voxels tile it) and a voxelised ellipsoid (to 1%), the principal
// axes and the body frame, and the bounding boxes of labels.
#include "preprocessing/grain_mass.hpp"

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <cmath>

using namespace regolith::prep;

namespace {

MaskVolume ellipsoid(double a, double b, double c) {  // semi-axes in voxels along x, y, z
  const Dims d{std::size_t(2 * a + 4), std::size_t(2 * b + 4), std::size_t(2 * c + 4)};
  MaskVolume m(d, 1e-5, 0);
  const double cx = 0.5 * (d.nx - 1), cy = 0.5 * (d.ny - 1), cz = 0.5 * (d.nz - 1);
  for (std::size_t z = 0; z < d.nz; ++z)
    for (std::size_t y = 0; y < d.ny; ++y)
      for (std::size_t x = 0; x < d.nx; ++x)
        m.at(x, y, z) = std::pow((x - cx) / a, 2) + std::pow((y - cy) / b, 2) + std::pow((z - cz) / c, 2) <= 1.0;
  return m;
}

}  // namespace

TEST(GrainMass, BoxMatchesAnalyticalInertiaExactly) {
  const double h = 2e-6, rho = 2700;
  const int a = 12, b = 8, c = 5;  // voxels along x, y, z
  MaskVolume m({a + 3, b + 2, c + 4}, h, 0);
  for (int z = 1; z < c + 1; ++z)
    for (int y = 1; y < b + 1; ++y)
      for (int x = 2; x < a + 2; ++x) m.at(x, y, z) = 1;
  const MassProperties p = mass_properties(grain_from_mask(m), rho);
  const double lx = a * h, ly = b * h, lz = c * h, mass = rho * lx * ly * lz;
  EXPECT_NEAR(p.mass, mass, 1e-12 * mass);
  EXPECT_NEAR(p.volume, lx * ly * lz, 1e-9 * lx * ly * lz);
  EXPECT_NEAR(p.centre_of_mass.x(), (2 + 0.5 * a) * h, 1e-9 * h);
  EXPECT_NEAR(p.centre_of_mass.y(), (1 + 0.5 * b) * h, 1e-9 * h);
  EXPECT_NEAR(p.centre_of_mass.z(), (1 + 0.5 * c) * h, 1e-9 * h);
  const double ix = mass * (ly * ly + lz * lz) / 12, iy = mass * (lx * lx + lz * lz) / 12,
               iz = mass * (lx * lx + ly * ly) / 12;
  EXPECT_NEAR(p.inertia(0, 0), ix, 1e-9 * ix);
  EXPECT_NEAR(p.inertia(1, 1), iy, 1e-9 * iy);
  EXPECT_NEAR(p.inertia(2, 2), iz, 1e-9 * iz);
  EXPECT_NEAR(p.inertia(0, 1), 0.0, 1e-9 * ix);
  // Ascending: the long x axis has the smallest moment.
  EXPECT_NEAR(p.principal_moments[0], ix, 1e-9 * ix);
  EXPECT_NEAR(p.principal_moments[2], iz, 1e-9 * iz);
  EXPECT_NEAR(std::abs(p.principal_axes(0, 0)), 1.0, 1e-9);
  EXPECT_GT(p.principal_axes.determinant(), 0.0);
}

TEST(GrainMass, EllipsoidMatchesAnalyticalInertiaToOnePercent) {
  const double h = 1e-5, rho = 3000;
  const MassProperties p = mass_properties(grain_from_mask(ellipsoid(18, 12, 8)), rho);
  const double a = 18 * h, b = 12 * h, c = 8 * h, mass = rho * 4.0 / 3.0 * M_PI * a * b * c;
  EXPECT_NEAR(p.mass, mass, 0.01 * mass);
  // Against the analytical tensor M (b^2 + c^2) / 5, ... of an ellipsoid of the voxels' mass M
  // (the voxelised ellipsoid's volume differs from 4/3 pi abc by about 1%).
  const double expected[3] = {(b * b + c * c) / 5, (a * a + c * c) / 5, (a * a + b * b) / 5};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(p.inertia(i, i), p.mass * expected[i], 0.01 * p.mass * expected[i]) << i;
    EXPECT_NEAR(p.principal_moments[i], p.mass * expected[i], 0.01 * p.mass * expected[i]) << i;
  }
  EXPECT_LT(std::abs(p.inertia(0, 1)) + std::abs(p.inertia(0, 2)) + std::abs(p.inertia(1, 2)),
            1e-6 * p.principal_moments[0]);
  EXPECT_NEAR(std::abs(p.principal_axes(0, 0)), 1.0, 1e-9);  // the long axis first
  EXPECT_NEAR(std::abs(p.principal_axes(2, 2)), 1.0, 1e-9);
  EXPECT_NEAR(to_body_frame(p, p.centre_of_mass).norm(), 0.0, 1e-15);
  const Eigen::Vector3d tip = p.centre_of_mass + Eigen::Vector3d(a, 0, 0);
  EXPECT_NEAR(std::abs(to_body_frame(p, tip).x()), a, 1e-12);
}

TEST(GrainMass, RejectsBadInput) {
  MaskVolume m({3, 3, 3}, 1e-6, 0);
  EXPECT_THROW(mass_properties(grain_from_mask(m), 2700), std::invalid_argument);  // empty
  m.at(1, 1, 1) = 1;
  EXPECT_THROW(mass_properties(grain_from_mask(m), 0.0), std::invalid_argument);
  EXPECT_NO_THROW(mass_properties(grain_from_mask(m), 2700));
}

TEST(GrainMass, LabelBoxesAndExtraction) {
  LabelVolume labels({10, 8, 6}, 1e-6, 0);
  labels.at(2, 3, 1) = 4;
  labels.at(5, 3, 4) = 4;
  labels.at(9, 7, 5) = 1;
  const auto boxes = label_boxes(labels);
  ASSERT_EQ(boxes.size(), 5u);
  EXPECT_EQ(boxes[4].voxels, 2u);
  EXPECT_EQ(boxes[4].lo, (std::array<std::uint32_t, 3>{2, 3, 1}));
  EXPECT_EQ(boxes[4].hi, (std::array<std::uint32_t, 3>{5, 3, 4}));
  EXPECT_EQ(boxes[2].voxels, 0u);
  const GrainVoxels g = extract_grain(labels, 4, boxes[4].lo, boxes[4].hi);
  EXPECT_EQ(g.voxels, 2u);
  EXPECT_TRUE(g.contains(2, 3, 1));
  EXPECT_TRUE(g.contains(5, 3, 4));
  EXPECT_FALSE(g.contains(9, 7, 5));
  EXPECT_FALSE(g.contains(3, 3, 1));
  EXPECT_THROW(extract_grain(labels, 1, {9, 7, 5}, {10, 7, 5}), std::invalid_argument);
}
