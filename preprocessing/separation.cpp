#include "preprocessing/separation.hpp"

#include "preprocessing/connected_components.hpp"
#include "preprocessing/watershed.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace regolith::prep {
namespace {

// Marker dynamic from the size of the grains themselves, so the default needs
// no grain size: the 95th percentile of the distance over the solid is about
// 0.63 of a typical grain's inscribed radius (for a ball, the share of the
// volume deeper than t is (1 - t/R)^3); maxima less than a fifth of that above
// their saddle are corners and ridges of one grain, not two grains.
template <class S>
double automatic_h(const Volume<S>& squared) {
  std::vector<std::uint64_t> counts;
  std::uint64_t total = 0;
  for (S v : squared.data) {
    if (!v) continue;
    if (v >= counts.size()) counts.resize(static_cast<std::size_t>(v) + 1, 0);
    ++counts[v];
    ++total;
  }
  if (!total) return 1.0;
  std::uint64_t seen = 0;
  std::size_t p95 = 0;
  for (; p95 < counts.size(); ++p95) {
    seen += counts[p95];
    if (seen >= total * 95 / 100) break;
  }
  return std::max(0.5, 0.2 * std::sqrt(static_cast<double>(p95)));
}

// Region merging on the watershed's adjacency graph: neighbouring regions
// whose saddle (the deepest point of their shared boundary in the distance map)
// lies within `ratio` of the lower region's peak are one grain whose distance
// map has two maxima (an elongated or angular grain), not two grains meeting at
// a neck. Relative, so it needs no grain size. Edges are taken from the highest
// saddle down, as in a merge tree. Returns the number of labels left.
template <class S>
std::uint32_t merge_shallow_regions(const Volume<S>& squared, const SeparationSettings& s, std::uint32_t count,
                                    LabelVolume& labels) {
  const Dims d = labels.dims;
  std::vector<float> peak(count + 1, 0.0f);
  struct Boundary {
    float saddle = 0.0f;
    std::uint32_t faces = 0;
    double gray = 0.0;  // summed over the faces, both sides
  };
  std::unordered_map<std::uint64_t, Boundary> boundary;
  const bool seams = s.gray != nullptr && s.neck_level > 0.0;
  auto depth = [&](std::size_t i) { return std::sqrt(static_cast<float>(squared.data[i])); };
  for (std::size_t z = 0; z < d.nz; ++z)
    for (std::size_t y = 0; y < d.ny; ++y)
      for (std::size_t x = 0; x < d.nx; ++x) {
        const std::size_t at = d.index(x, y, z);
        const std::uint32_t a = labels.data[at];
        if (!a) continue;
        const float da = depth(at);
        peak[a] = std::max(peak[a], da);
        auto look = [&](bool inside, std::size_t q) {
          if (!inside) return;
          const std::uint32_t b = labels.data[q];
          if (!b || b == a) return;
          Boundary& e = boundary[(static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b)];
          e.saddle = std::max(e.saddle, std::min(da, depth(q)));
          ++e.faces;
          if (seams) e.gray += s.gray->data[at] + s.gray->data[q];
        };
        look(x + 1 < d.nx, at + 1);
        look(y + 1 < d.ny, at + d.nx);
        look(z + 1 < d.nz, at + d.nx * d.ny);
      }
  struct Edge {
    std::uint32_t a, b;
    float s;
    bool bright;
  };
  std::vector<Edge> edges;
  edges.reserve(boundary.size());
  for (const auto& [key, e] : boundary) {
    // Two grains in contact leave a darker seam (partial volume across the
    // contact); a neck inside one grain is solid through.
    const bool bright = seams && e.faces >= 8 && e.gray / (2.0 * e.faces) > s.neck_level;
    edges.push_back(
        {static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key & 0xffffffffu), e.saddle, bright});
  }
  // Highest saddle first; ties by label pair, so the result does not depend on
  // the hash map's order.
  std::sort(edges.begin(), edges.end(),
            [](const Edge& l, const Edge& r) { return l.s != r.s ? l.s > r.s : (l.a != r.a ? l.a < r.a : l.b < r.b); });
  std::vector<std::uint32_t> parent(count + 1);
  for (std::uint32_t k = 0; k <= count; ++k) parent[k] = k;
  auto find = [&](std::uint32_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  for (const Edge& e : edges) {
    const std::uint32_t ra = find(e.a), rb = find(e.b);
    if (ra == rb) continue;
    const float low = std::min(peak[ra], peak[rb]);
    const bool shallow = low - e.s < static_cast<float>(s.merge_ratio) * low;
    if (!shallow && !e.bright) continue;
    const std::uint32_t keep = std::min(ra, rb), gone = std::max(ra, rb);
    parent[gone] = keep;
    peak[keep] = std::max(peak[ra], peak[rb]);
  }
  std::vector<std::uint32_t> compact(count + 1, 0);
  std::uint32_t next = 0;
  for (std::uint32_t k = 1; k <= count; ++k)
    if (find(k) == k) compact[k] = ++next;
  for (std::uint32_t& l : labels.data)
    if (l) l = compact[find(l)];
  return next;
}

template <class S>
SeparationReport watershed_on(const Volume<S>& squared, const SeparationSettings& s, LabelVolume& labels) {
  SeparationReport r;
  r.h_used = s.h > 0.0 ? s.h : automatic_h(squared);
  r.markers = hmaxima_markers(squared, r.h_used, labels);
  r.labels = flood_from_markers(squared, labels);
  r.labels = merge_shallow_regions(squared, s, r.labels, labels);
  return r;
}

}  // namespace

SeparationReport separate_watershed(MaskVolume&& mask, const SeparationSettings& s, const Executor& exec,
                                    LabelVolume& labels) {
  Volume<std::uint32_t> squared = squared_distance_transform(mask, exec);
  MaskVolume().data.swap(mask.data);  // the distance map is 0 exactly off the mask
  // Grains less than 256 voxels deep (nearly always) fit 16-bit squared
  // distances: half the memory of the largest volume held.
  const std::uint32_t deepest = *std::max_element(squared.data.begin(), squared.data.end());
  if (deepest > 65535) return watershed_on(squared, s, labels);
  Volume<std::uint16_t> narrow(squared.dims, squared.voxel_size, 0);
  for (std::size_t i = 0; i < squared.size(); ++i) narrow.data[i] = static_cast<std::uint16_t>(squared.data[i]);
  Volume<std::uint32_t>().data.swap(squared.data);
  return watershed_on(narrow, s, labels);
}

SeparationReport separate_erosion(MaskVolume&& mask, const SeparationSettings& s, const Executor&,
                                  LabelVolume& labels) {
  const int k = std::clamp(s.erosions, 0, 254);
  const Volume<std::uint8_t> depth = erosion_depth(mask, s.erosion_neighbourhood, static_cast<std::uint8_t>(k + 1));
  MaskVolume().data.swap(mask.data);  // the depth is 0 exactly off the mask
  MaskVolume core(depth.dims, depth.voxel_size, 0);
  for (std::size_t i = 0; i < depth.size(); ++i) core.data[i] = depth.data[i] > k;
  SeparationReport r;
  r.markers = label_components(core, Neighbourhood::six, labels);
  r.labels = flood_from_markers(depth, labels);
  return r;
}

}  // namespace regolith::prep
