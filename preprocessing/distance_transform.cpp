#include "preprocessing/distance_transform.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace regolith::prep {
namespace {

constexpr std::uint64_t kInf = std::numeric_limits<std::uint32_t>::max();

// 1D squared distance transform of f (in place) by the lower envelope of
// parabolas; f holds 0 on background and kInf elsewhere on the first pass.
void envelope_1d(std::vector<std::uint64_t>& f, std::vector<std::uint64_t>& d, std::vector<std::int64_t>& v,
                 std::vector<double>& z) {
  const std::int64_t n = static_cast<std::int64_t>(f.size());
  std::int64_t k = -1;
  for (std::int64_t q = 0; q < n; ++q) {
    if (f[q] >= kInf) continue;
    const double fq = static_cast<double>(f[q]);
    double s = 0.0;
    while (k >= 0) {
      const std::int64_t p = v[k];
      s = ((fq + static_cast<double>(q * q)) - (static_cast<double>(f[p]) + static_cast<double>(p * p))) /
          (2.0 * static_cast<double>(q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -std::numeric_limits<double>::infinity() : s;
  }
  if (k < 0) {
    std::fill(d.begin(), d.end(), kInf);
  } else {
    std::int64_t j = 0;
    for (std::int64_t q = 0; q < n; ++q) {
      while (j < k && z[j + 1] < static_cast<double>(q)) ++j;
      const std::int64_t p = v[j];
      d[q] = std::min<std::uint64_t>(kInf, f[p] + static_cast<std::uint64_t>((q - p) * (q - p)));
    }
  }
  f.swap(d);
}

}  // namespace

Volume<std::uint32_t> squared_distance_transform(const MaskVolume& mask, const Executor& exec) {
  const Dims dm = mask.dims;
  Volume<std::uint32_t> out(dm, mask.voxel_size, 0);
  const std::array<std::size_t, 3> len{dm.nx, dm.ny, dm.nz};
  const std::array<std::size_t, 3> stride{1, dm.nx, dm.nx * dm.ny};
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    const std::size_t lines = len[a1] * len[a2];
    exec.for_range(lines, 64, [&](std::size_t begin, std::size_t end) {
      std::vector<std::uint64_t> f(len[axis]), d(len[axis]);
      std::vector<std::int64_t> v(len[axis]);
      std::vector<double> z(len[axis] + 1);
      for (std::size_t line = begin; line < end; ++line) {
        const std::size_t base = (line % len[a1]) * stride[a1] + (line / len[a1]) * stride[a2];
        for (std::size_t i = 0; i < len[axis]; ++i) {
          const std::size_t at = base + i * stride[axis];
          f[i] = axis == 0 ? (mask.data[at] ? kInf : 0) : out.data[at];
        }
        envelope_1d(f, d, v, z);
        for (std::size_t i = 0; i < len[axis]; ++i)
          out.data[base + i * stride[axis]] = static_cast<std::uint32_t>(f[i]);
      }
    });
  }
  return out;
}

Volume<std::uint8_t> erosion_depth(const MaskVolume& mask, Neighbourhood nb, std::uint8_t cap) {
  // Two-pass chamfer with unit weights: exact city-block (6) or chessboard (26)
  // distance, which is the erosion count for that structuring element.
  const Dims dm = mask.dims;
  Volume<std::uint8_t> depth(dm, mask.voxel_size, 0);
  for (std::size_t i = 0; i < mask.size(); ++i) depth.data[i] = mask.data[i] ? cap : 0;
  const bool full = nb == Neighbourhood::twenty_six;
  auto pass = [&](int dir) {
    const long nx = static_cast<long>(dm.nx), ny = static_cast<long>(dm.ny), nz = static_cast<long>(dm.nz);
    for (long zi = 0; zi < nz; ++zi)
      for (long yi = 0; yi < ny; ++yi)
        for (long xi = 0; xi < nx; ++xi) {
          const long z = dir > 0 ? zi : nz - 1 - zi, y = dir > 0 ? yi : ny - 1 - yi, x = dir > 0 ? xi : nx - 1 - xi;
          std::uint8_t& here = depth.data[dm.index(x, y, z)];
          if (here == 0) continue;
          int best = here;
          // Neighbours already visited in this scan direction.
          for (long dz = -1; dz <= 0; ++dz)
            for (long dy = -1; dy <= 1; ++dy)
              for (long dx = -1; dx <= 1; ++dx) {
                if (dz == 0 && (dy > 0 || (dy == 0 && dx >= 0))) continue;
                if (!full && std::abs(dx) + std::abs(dy) + std::abs(dz) != 1) continue;
                const long X = x + dir * dx, Y = y + dir * dy, Z = z + dir * dz;
                if (X < 0 || Y < 0 || Z < 0 || X >= nx || Y >= ny || Z >= nz) continue;
                best = std::min(best, depth.data[dm.index(X, Y, Z)] + 1);
              }
          here = static_cast<std::uint8_t>(best);
        }
  };
  pass(+1);
  pass(-1);
  return depth;
}

}  // namespace regolith::prep
