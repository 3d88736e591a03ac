#include "preprocessing/surface_error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace regolith::prep {

double equivalent_radius(std::size_t voxels) { return std::cbrt(3.0 * double(voxels) / (4.0 * std::numbers::pi)); }

std::size_t representing_sphere(const Eigen::Vector3d& p, std::span<const Sphere> spheres) {
  std::size_t best = 0;
  double best_gap = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const double gap = std::abs((p - spheres[k].centre).norm() - spheres[k].radius);
    if (gap < best_gap) best_gap = gap, best = k;
  }
  return best;
}

double surface_error(std::span<const Eigen::Vector3d> points, std::span<const Sphere> spheres, double req) {
  if (points.empty() || spheres.empty() || !(req > 0.0))
    throw std::invalid_argument("surface error: needs surface points, spheres and Req > 0");
  double sum = 0.0;
  for (const auto& p : points) {
    const Sphere& s = spheres[representing_sphere(p, spheres)];
    sum += std::abs((p - s.centre).norm() - s.radius);
  }
  return sum / (double(points.size()) * req);
}

double clump_volume_ratio(const GrainVoxels& g, std::span<const Sphere> spheres, int samples) {
  if (spheres.empty() || g.voxels == 0) return 0.0;
  samples = std::max(1, samples);
  Eigen::Vector3d lo = spheres[0].centre, hi = spheres[0].centre;
  for (const auto& s : spheres) {
    lo = lo.cwiseMin((s.centre.array() - s.radius).matrix());
    hi = hi.cwiseMax((s.centre.array() + s.radius).matrix());
  }
  // A bitmap of sub-samples over the spheres' bounding box; each sphere marks the
  // samples of its own box, so the cost is the spheres' volume, not box x K.
  const double step = 1.0 / samples;
  std::array<long, 3> a{}, n{};
  for (int i = 0; i < 3; ++i) {
    a[i] = long(std::floor(lo[i])) - 1;
    n[i] = (long(std::ceil(hi[i])) + 2 - a[i]) * samples;
  }
  std::vector<std::uint8_t> hit(std::size_t(n[0] * n[1] * n[2]), 0);
  auto coord = [&](int axis, long i) { return a[axis] - 0.5 + (double(i) + 0.5) * step; };
  for (const auto& s : spheres) {
    std::array<long, 3> i0{}, i1{};
    for (int i = 0; i < 3; ++i) {
      i0[i] = std::max(0L, long(std::floor((s.centre[i] - s.radius - a[i] + 0.5) * samples)));
      i1[i] = std::min(n[i] - 1, long(std::ceil((s.centre[i] + s.radius - a[i] + 0.5) * samples)));
    }
    const double r2 = s.radius * s.radius;
    for (long z = i0[2]; z <= i1[2]; ++z) {
      const double dz = coord(2, z) - s.centre[2];
      for (long y = i0[1]; y <= i1[1]; ++y) {
        const double dy = coord(1, y) - s.centre[1];
        const double rest = r2 - dz * dz - dy * dy;
        if (rest < 0.0) continue;
        for (long x = i0[0]; x <= i1[0]; ++x) {
          const double dx = coord(0, x) - s.centre[0];
          if (dx * dx <= rest) hit[std::size_t((z * n[1] + y) * n[0] + x)] = 1;
        }
      }
    }
  }
  std::size_t inside = 0;
  for (const auto v : hit) inside += v;
  return double(inside) / (double(samples * samples * samples) * double(g.voxels));
}

}  // namespace regolith::prep
