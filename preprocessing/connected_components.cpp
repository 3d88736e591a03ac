#include "preprocessing/connected_components.hpp"

#include <cstdlib>
#include <vector>

namespace regolith::prep {
namespace {

struct UnionFind {
  std::vector<std::uint32_t> parent;
  std::uint32_t make() {
    parent.push_back(static_cast<std::uint32_t>(parent.size()));
    return parent.back();
  }
  std::uint32_t find(std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a < b)
      parent[b] = a;
    else if (b < a)
      parent[a] = b;
  }
};

}  // namespace

std::uint32_t label_components(const MaskVolume& mask, Neighbourhood nb, LabelVolume& labels) {
  const Dims d = mask.dims;
  labels = LabelVolume(d, mask.voxel_size, 0);
  UnionFind uf;
  uf.make();  // 0 = background
  const bool full = nb == Neighbourhood::twenty_six;
  const long nx = static_cast<long>(d.nx), ny = static_cast<long>(d.ny);
  for (std::size_t z = 0; z < d.nz; ++z)
    for (std::size_t y = 0; y < d.ny; ++y)
      for (std::size_t x = 0; x < d.nx; ++x) {
        const std::size_t at = d.index(x, y, z);
        if (!mask.data[at]) continue;
        std::uint32_t mine = 0;
        // Already-visited neighbours: z-1 layer, y-1 row, x-1.
        for (long dz = -1; dz <= 0; ++dz)
          for (long dy = -1; dy <= 1; ++dy)
            for (long dx = -1; dx <= 1; ++dx) {
              if (dz == 0 && (dy > 0 || (dy == 0 && dx >= 0))) continue;
              if (!full && std::abs(dx) + std::abs(dy) + std::abs(dz) != 1) continue;
              const long X = static_cast<long>(x) + dx, Y = static_cast<long>(y) + dy, Z = static_cast<long>(z) + dz;
              if (X < 0 || Y < 0 || Z < 0 || X >= nx || Y >= ny) continue;
              const std::uint32_t other = labels.data[d.index(X, Y, Z)];
              if (!other) continue;
              if (!mine)
                mine = other;
              else
                uf.unite(mine, other);
            }
        labels.data[at] = mine ? mine : uf.make();
      }
  // Resolve to compact labels in order of first appearance.
  std::vector<std::uint32_t> compact(uf.parent.size(), 0);
  std::uint32_t next = 0;
  for (std::uint32_t& l : labels.data) {
    if (!l) continue;
    const std::uint32_t root = uf.find(l);
    if (!compact[root]) compact[root] = ++next;
    l = compact[root];
  }
  return next;
}

}  // namespace regolith::prep
