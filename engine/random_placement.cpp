#include "engine/random_placement.hpp"

#include "engine/random.hpp"
#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace regolith {
namespace {

// Spheres binned on a grid of cells at least the largest diameter wide, so a
// free-space test looks at 27 cells.
class SphereGrid {
 public:
  SphereGrid(double cell, double depth) : cell_(cell), depth_(depth), ny_(std::max(1, int(std::floor(depth / cell)))) {}

  bool free(const Vec3& x, double r, std::span<const Vec3> centre, std::span<const double> radius) const {
    const auto [ix, iy, iz] = cell_of(x);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key(ix + dx, wrap_y(iy + dy), iz + dz));
          if (it == cells_.end()) continue;
          for (std::size_t k : it->second) {
            Vec3 d = centre[k] - x;
            d.y() -= depth_ * std::round(d.y() / depth_);
            const double reach = radius[k] + r;
            if (d.squaredNorm() < reach * reach) return false;
          }
        }
    return true;
  }
  void add(const Vec3& x, std::size_t index) {
    const auto [ix, iy, iz] = cell_of(x);
    cells_[key(ix, iy, iz)].push_back(index);
  }

 private:
  struct Cell {
    int x, y, z;
  };
  Cell cell_of(const Vec3& x) const {
    return {int(std::floor(x.x() / cell_)), wrap_y(int(std::floor(x.y() / (depth_ / ny_)))),
            int(std::floor(x.z() / cell_))};
  }
  // With fewer than three cells across the depth, every y neighbour is the same cell.
  int wrap_y(int iy) const { return ny_ < 3 ? 0 : ((iy % ny_) + ny_) % ny_; }
  static std::int64_t key(int x, int y, int z) {
    return (std::int64_t(x) << 42) ^ (std::int64_t(y + (1 << 20)) << 21) ^ std::int64_t(z + (1 << 20));
  }

  double cell_, depth_;
  int ny_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
};

}  // namespace

std::vector<Vec3> place_spheres(const PlacementBox& box, std::span<const double> radius) {
  double r_max = 0.0;
  for (double r : radius) r_max = std::max(r_max, r);
  if (2.0 * r_max >= box.width)
    throw SetupError("specimen.width: " + std::to_string(box.width) + " m cannot hold a grain " +
                     std::to_string(2.0 * r_max) + " m across");
  SphereGrid grid(2.0 * r_max, box.depth);
  Random rng(box.seed);
  std::vector<Vec3> centre(radius.size());
  double height = std::max(box.height, box.floor + 2.0 * r_max);
  for (std::size_t k = 0; k < radius.size(); ++k) {
    const double r = radius[k];
    for (int tries = 0;; ++tries) {
      if (tries == box.attempts) {
        height *= 1.05;
        tries = 0;
      }
      const Vec3 x(rng.uniform(r, box.width - r), rng.uniform(0.0, box.depth),
                   rng.uniform(box.floor + r, std::max(box.floor + r, height - r)));
      if (grid.free(x, r, std::span(centre).first(k), radius.first(k))) {
        centre[k] = x;
        grid.add(x, k);
        break;
      }
    }
  }
  return centre;
}

}  // namespace regolith
