// Clump fitting on shapes with known answers: a ball fitted by one sphere (Es
// near 0), an ellipsoid whose Es falls with K, attraction against the inscribed
// spheres, surface points on the voxel faces, Es by hand, degenerate grains
// skipped with a reason, and the same library for 1 and 2 threads.
#include "preprocessing/clump_fit.hpp"
#include "preprocessing/grain_library.hpp"
#include "preprocessing/grain_measure.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace regolith;
using namespace regolith::prep;

namespace {

// Ellipsoid of semi-axes a, b, c (voxels, along x, y, z) centred at (cx, cy, cz), written as `label`.
void paint(LabelVolume& v, double cx, double cy, double cz, double a, double b, double c, std::uint32_t label) {
  for (std::size_t z = 0; z < v.dims.nz; ++z)
    for (std::size_t y = 0; y < v.dims.ny; ++y)
      for (std::size_t x = 0; x < v.dims.nx; ++x)
        if (std::pow((x - cx) / a, 2) + std::pow((y - cy) / b, 2) + std::pow((z - cz) / c, 2) <= 1.0)
          v.at(x, y, z) = label;
}

GrainVoxels ellipsoid_grain(double a, double b, double c) {
  LabelVolume v({std::size_t(2 * a + 4), std::size_t(2 * b + 4), std::size_t(2 * c + 4)}, 1e-6, 0);
  paint(v, 0.5 * (v.dims.nx - 1), 0.5 * (v.dims.ny - 1), 0.5 * (v.dims.nz - 1), a, b, c, 1);
  const auto boxes = label_boxes(v);
  return extract_grain(v, 1, boxes[1].lo, boxes[1].hi);
}

double fit_es(const GrainVoxels& g, const char* method, int k) {
  ClumpFitSettings s;
  s.spheres = k;
  const ClumpFit f = find_clump_method(method)->fit(g, surface_points(g), s);
  EXPECT_EQ(int(f.spheres.size()), k);
  EXPECT_TRUE(f.converged);
  // The reported Es is that of the returned spheres.
  EXPECT_NEAR(f.surface_error, surface_error(surface_points(g).points, f.spheres, equivalent_radius(g.voxels)), 1e-12);
  return f.surface_error;
}

}  // namespace

TEST(ClumpFit, SurfacePointsAreExposedFaceCentres) {
  MaskVolume m({2, 2, 2}, 1e-6, 1);
  const SurfacePoints s = surface_points(grain_from_mask(m));
  ASSERT_EQ(s.points.size(), 24u);
  for (std::size_t j = 0; j < s.points.size(); ++j) {
    // On the cube [-0.5, 1.5]^3: one coordinate on a face, the other two at voxel centres.
    int on_face = 0;
    for (int a = 0; a < 3; ++a) on_face += std::abs(s.points[j][a] - 0.5) == 1.0;
    EXPECT_EQ(on_face, 1);
    EXPECT_DOUBLE_EQ(s.normals[j].norm(), 1.0);
    EXPECT_GT((s.points[j] - Eigen::Vector3d(0.5, 0.5, 0.5)).dot(s.normals[j]), 0.0);
  }
}

TEST(ClumpFit, SurfaceErrorByHand) {
  const std::vector<Eigen::Vector3d> points{{2, 0, 0}, {0, 3, 0}, {10, 0, 0}};
  const std::vector<Sphere> spheres{{{0, 0, 0}, 2.0}, {{10, 0, 0}, 1.0}};
  // |2-2| = 0; |3-2| = 1 (sphere 0; sphere 1 is |sqrt(109)-1| away); |0-1| = 1 (sphere 1).
  EXPECT_EQ(representing_sphere(points[2], spheres), 1u);
  EXPECT_NEAR(surface_error(points, spheres, 2.0), 2.0 / (3 * 2.0), 1e-12);
  EXPECT_THROW(surface_error(points, {}, 2.0), std::invalid_argument);
}

TEST(ClumpFit, BallFittedByOneSphereHasEsNearZero) {
  const GrainVoxels g = ellipsoid_grain(8, 8, 8);
  EXPECT_LT(fit_es(g, "attraction", 1), 0.03);
  // The inscribed sphere sits on a voxel centre half a voxel inside the surface: coarser.
  EXPECT_LT(fit_es(g, "inscribed", 1), 0.2);
  ClumpFitSettings s;
  s.spheres = 1;
  const ClumpFit f = fit_attraction(g, surface_points(g), s);
  EXPECT_NEAR(f.spheres[0].radius, 8.0, 0.6);
  EXPECT_NEAR(clump_volume_ratio(g, f.spheres), 1.0, 0.06);
}

TEST(ClumpFit, EllipsoidErrorFallsWithK) {
  const GrainVoxels g = ellipsoid_grain(12, 7, 5);
  const double e1 = fit_es(g, "attraction", 1), e3 = fit_es(g, "attraction", 3), e8 = fit_es(g, "attraction", 8);
  EXPECT_GT(e1, e3);
  EXPECT_GT(e3, e8);
  EXPECT_LT(e8, 0.06);
  EXPECT_LT(e8, fit_es(g, "inscribed", 8));  // attraction is the better method at this K
}

TEST(ClumpFit, SpheresStayInsideTheGrain) {
  const GrainVoxels g = ellipsoid_grain(12, 7, 5);
  ClumpFitSettings s;
  s.spheres = 6;
  const SurfacePoints sp = surface_points(g);
  const ClumpFit f = fit_attraction(g, sp, s);
  for (const auto& sphere : f.spheres) {
    EXPECT_TRUE(
        g.contains(std::lround(sphere.centre.x()), std::lround(sphere.centre.y()), std::lround(sphere.centre.z())));
    double nearest = 1e9;
    for (const auto& p : sp.points) nearest = std::min(nearest, (p - sphere.centre).norm());
    EXPECT_LE(sphere.radius, nearest + s.max_protrusion + 1e-9);
  }
}

TEST(ClumpFit, MethodTable) {
  ASSERT_NE(find_clump_method("attraction"), nullptr);
  ASSERT_NE(find_clump_method("inscribed"), nullptr);
  EXPECT_EQ(find_clump_method("nope"), nullptr);
}

TEST(ClumpFit, DegenerateGrainsAreSkippedWithAReason) {
  LabelVolume v({40, 24, 24}, 1e-6, 0);
  paint(v, 10, 11, 11, 6, 6, 6, 1);                            // a ball: fitted
  v.at(30, 3, 3) = 2, v.at(31, 3, 3) = 2, v.at(30, 4, 3) = 2;  // three voxels
  for (std::size_t y = 8; y < 20; ++y)                         // a flat one-voxel sheet
    for (std::size_t x = 24; x < 36; ++x) v.at(x, y, 12) = 3;
  for (std::size_t y = 8; y < 20; ++y)  // two voxels thick: no interior
    for (std::size_t x = 24; x < 36; ++x) v.at(x, y, 17) = v.at(x, y, 18) = 4;
  const auto grains = measure_grains(v);
  LibraryBuildSettings s;
  s.fit.spheres = 4;
  const LibraryBuild b = build_grain_library(v, grains, s, Executor(1));
  ASSERT_EQ(b.library.grains.size(), 1u);
  EXPECT_EQ(b.library.grains[0].label, 1u);
  ASSERT_EQ(b.skipped.size(), 3u);
  EXPECT_EQ(b.skipped[0].label, 2u);
  EXPECT_NE(b.skipped[0].reason.find("only 3 voxels"), std::string::npos) << b.skipped[0].reason;
  EXPECT_NE(b.skipped[1].reason.find("one voxel thick along z"), std::string::npos) << b.skipped[1].reason;
  EXPECT_NE(b.skipped[2].reason.find("no interior voxel"), std::string::npos) << b.skipped[2].reason;
  s.method = "nope";
  EXPECT_THROW(build_grain_library(v, grains, s, Executor(1)), std::invalid_argument);
}

TEST(ClumpFit, SameLibraryForOneAndTwoThreads) {
  LabelVolume v({48, 30, 30}, 6e-6, 0);
  paint(v, 9, 10, 12, 7, 5, 4, 1);
  paint(v, 24, 14, 14, 6, 6, 9, 2);
  paint(v, 38, 16, 15, 8, 4, 6, 3);
  paint(v, 12, 22, 20, 4, 6, 5, 4);
  const auto grains = measure_grains(v);
  LibraryBuildSettings s;
  s.fit.spheres = 5;
  const LibraryBuild one = build_grain_library(v, grains, s, Executor(1));
  const LibraryBuild two = build_grain_library(v, grains, s, Executor(2));
  ASSERT_EQ(one.library.grains.size(), 4u);
  ASSERT_EQ(two.library.grains.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const auto &a = one.library.grains[k], &b = two.library.grains[k];
    EXPECT_EQ(a.surface_error, b.surface_error);
    ASSERT_EQ(a.radii, b.radii);
    for (std::size_t i = 0; i < a.radii.size(); ++i) EXPECT_EQ(a.centres[i], b.centres[i]);
    EXPECT_EQ(a.mass.inertia, b.mass.inertia);
  }
}
