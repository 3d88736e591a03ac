// Private to the phantom generator (not installed API): its random numbers
// and the angular grain shapes (convex hulls of points on Table 1 ellipsoids,
// and two-lobed necked grains), as face planes that can be scanned line by line
// for the partial volume. Used by phantom.cpp (deposition) only.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

namespace regolith::prep::phantom_detail {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr double kBaMean = 0.723, kBaSd = 0.132, kCbMean = 0.694, kCbSd = 0.143;  // Table 1, FJS-1
constexpr double kInf = std::numeric_limits<double>::infinity();

// mt19937_64 with our own conversions: the sequence is fixed by the standard.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }  // lo..hi
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  Vec3 direction() {
    const double z = uniform(-1.0, 1.0), phi = 2.0 * std::numbers::pi * uniform(), s = std::sqrt(1.0 - z * z);
    return {s * std::cos(phi), s * std::sin(phi), z};
  }
  Mat3 rotation() {  // uniform (Shoemake)
    const double u1 = uniform(), u2 = uniform(), u3 = uniform();
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    const double t2 = 2.0 * std::numbers::pi * u2, t3 = 2.0 * std::numbers::pi * u3;
    return Eigen::Quaterniond(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3))
        .normalized()
        .toRotationMatrix();
  }

 private:
  std::mt19937_64 engine_;
};

struct Plane {
  double nx, ny, nz, d;  // inside: nx x + ny y + nz z <= d
};

struct Lobe {  // a convex polyhedron: its face planes and vertices
  std::vector<Plane> planes;
  std::vector<Vec3> vertices;
  Vec3 lo, hi;  // bounding box
};

using Shape = std::vector<Lobe>;  // one lobe (convex) or two (necked)
using Spans = std::array<std::pair<double, double>, 2>;

/// The x intervals of the line (y, z) inside the shape (one per lobe); returns how many.
int shape_spans(const Shape& shape, double y, double z, Spans& out);

/// p -> a p + t for every lobe.
void transform(Shape& shape, const Mat3& a, const Vec3& t);

/// A random grain of the given equivalent diameter (voxels), centred at the origin.
Shape grain_shape(Rng& rng, double diameter, bool necked);

}  // namespace regolith::prep::phantom_detail
