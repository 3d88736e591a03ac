// LIBRARY.h5 written and read back field by field, CLUMPS.csv's columns and
// units, errors on a file that is not a library, and the built-in default
// library: deterministic, cached on first use and read back from the cache.
#include "preprocessing/default_library.hpp"
#include "preprocessing/grain_library.hpp"
#include "preprocessing/grain_measure.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <fstream>
#include <sstream>

using namespace regolith;
using namespace regolith::prep;

namespace {

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("regolith-test-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

LibraryBuild two_grains() {
  LabelVolume v({40, 24, 24}, 6e-6, 0);
  for (std::size_t z = 0; z < 24; ++z)
    for (std::size_t y = 0; y < 24; ++y)
      for (std::size_t x = 0; x < 40; ++x) {
        if (std::pow((x - 10.0) / 7, 2) + std::pow((y - 11.0) / 5, 2) + std::pow((z - 12.0) / 4, 2) <= 1)
          v.at(x, y, z) = 3;
        if (std::pow((x - 28.0) / 5, 2) + std::pow((y - 12.0) / 8, 2) + std::pow((z - 11.0) / 6, 2) <= 1)
          v.at(x, y, z) = 7;
      }
  LibraryBuildSettings s;
  s.fit.spheres = 4;
  LibraryBuild b = build_grain_library(v, measure_grains(v), s, Executor(1));
  b.library.source = "two ellipsoids";
  return b;
}

}  // namespace

TEST(GrainLibrary, WriteReadRoundTrip) {
  const GrainLibrary lib = two_grains().library;
  ASSERT_EQ(lib.grains.size(), 2u);
  const auto dir = temp_dir("library");
  write_grain_library(dir / "LIBRARY.h5", lib);
  const GrainLibrary back = read_grain_library(dir / "LIBRARY.h5");
  EXPECT_EQ(back.method, "attraction");
  EXPECT_EQ(back.spheres_per_grain, 4);
  EXPECT_EQ(back.density, 2700.0);
  EXPECT_EQ(back.voxel_size, 6e-6);
  EXPECT_EQ(back.source, "two ellipsoids");
  ASSERT_EQ(back.grains.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto &a = lib.grains[k], &b = back.grains[k];
    EXPECT_EQ(a.label, b.label);
    EXPECT_EQ(a.radii, b.radii);
    EXPECT_EQ(a.centres, b.centres);
    EXPECT_EQ(a.centres_source, b.centres_source);
    EXPECT_EQ(a.mass.mass, b.mass.mass);
    EXPECT_EQ(a.mass.volume, b.mass.volume);
    EXPECT_EQ(a.mass.centre_of_mass, b.mass.centre_of_mass);
    EXPECT_EQ(a.mass.inertia, b.mass.inertia);
    EXPECT_EQ(a.mass.principal_moments, b.mass.principal_moments);
    EXPECT_EQ(a.mass.principal_axes, b.mass.principal_axes);
    EXPECT_EQ(a.surface_error, b.surface_error);
    EXPECT_EQ(a.volume_ratio, b.volume_ratio);
    EXPECT_EQ(a.b_over_a, b.b_over_a);
    EXPECT_EQ(a.c_over_b, b.c_over_b);
    EXPECT_EQ(a.equivalent_radius, b.equivalent_radius);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.converged, b.converged);
  }
  EXPECT_EQ(back.grains[0].label, 3u);
  EXPECT_EQ(back.grains[1].label, 7u);
  // The body frame is the principal frame: the spheres, mapped back, sit where they were fitted.
  const auto& g = back.grains[1];
  for (std::size_t i = 0; i < g.radii.size(); ++i)
    EXPECT_LT((g.mass.principal_axes * g.centres[i] + g.mass.centre_of_mass - g.centres_source[i]).norm(), 1e-15);
  std::filesystem::remove_all(dir);
}

TEST(GrainLibrary, RejectsOtherFilesAndEmptyLibraries) {
  const auto dir = temp_dir("notlib");
  EXPECT_THROW(write_grain_library(dir / "empty.h5", GrainLibrary{}), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "empty.h5"));
  { std::ofstream(dir / "junk.h5") << "not hdf5"; }
  EXPECT_THROW(read_grain_library(dir / "junk.h5"), InputError);
  EXPECT_THROW(read_grain_library(dir / "missing.h5"), InputError);
  std::filesystem::remove_all(dir);
}

TEST(GrainLibrary, ClumpsCsvColumnsInVoxelUnits) {
  const GrainLibrary lib = two_grains().library;
  const auto dir = temp_dir("csv");
  write_clumps_csv(dir / "CLUMPS.csv", lib);
  std::ifstream in(dir / "CLUMPS.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "label,x,y,z,r");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 5u);
    const GrainTemplate& g = lib.grains[rows < 4 ? 0 : 1];
    const std::size_t k = rows % 4;
    EXPECT_EQ(v[0], double(g.label));
    EXPECT_NEAR(v[1], g.centres_source[k].x() / 6e-6 - 0.5, 1e-6);
    EXPECT_NEAR(v[4], g.radii[k] / 6e-6, 1e-6);
    if (g.label == 3) {
      EXPECT_NEAR(v[1], 10.0, 7.0);  // inside the ellipsoid at x = 10 +- 7 voxels
    }
    ++rows;
  }
  EXPECT_EQ(rows, 8u);
  std::filesystem::remove_all(dir);
}

TEST(GrainLibrary, DefaultLibraryIsDeterministicAndCached) {
  DefaultLibrarySpec spec;
  spec.size = 64;
  spec.spheres = 3;
  const auto dir = temp_dir("default");
  const GrainLibrary first = default_grain_library(dir, Executor(2), spec);
  ASSERT_TRUE(std::filesystem::exists(default_library_path(dir, spec)));
  ASSERT_GE(first.grains.size(), 2u);
  const GrainLibrary cached = default_grain_library(dir, Executor(1), spec);
  const GrainLibrary serial = make_default_grain_library(Executor(1), spec);
  ASSERT_EQ(cached.grains.size(), first.grains.size());
  ASSERT_EQ(serial.grains.size(), first.grains.size());
  for (std::size_t k = 0; k < first.grains.size(); ++k) {
    EXPECT_EQ(cached.grains[k].radii, first.grains[k].radii);
    EXPECT_EQ(serial.grains[k].radii, first.grains[k].radii);
    EXPECT_EQ(serial.grains[k].centres, first.grains[k].centres);
    EXPECT_EQ(first.grains[k].radii.size(), 3u);
    EXPECT_GT(first.grains[k].mass.mass, 0.0);
  }
  EXPECT_NE(first.source.find("phantom"), std::string::npos);
  std::filesystem::remove_all(dir);
}
