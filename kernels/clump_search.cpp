// The candidate search over cells of clumps' bounding spheres: first the clumps
// near each clump, then each element against the elements of those clumps that
// can reach its own clump's bounding sphere. For a library of ten-sphere grains
// whose largest sphere is three times the mean, element cells sized for that
// sphere hold dozens of elements each, most of them out of reach; clump cells
// hold a few.
#include "kernels/candidate_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numeric>
#include <utility>

namespace regolith {
namespace {

// Appends entry(s) to list for each s in [from, to) where in_reach(s), without
// a branch per entry: which entries are in reach is not predictable, and a
// missed branch costs more than the test. Each entry is written, and the size
// moves on by the test's result.
template <class T, class Entry, class InReach>
void append_in_reach(std::vector<T>& list, std::size_t from, std::size_t to, Entry&& entry, InReach&& in_reach) {
  std::size_t size = list.size();
  list.resize(size + (to - from));
  for (std::size_t s = from; s < to; ++s) {
    list[size] = entry(s);
    size += in_reach(s) ? 1 : 0;
  }
  list.resize(size);
}

// Derives each clump's element range from the owners; false if some clump's
// elements are not contiguous, or a clump's come before those of a clump of
// lower id (then "a later clump" and "a clump of higher id" would differ).
bool clump_ranges(std::span<const ClumpId> owner, std::size_t clumps, CellGrid& grid) {
  grid.clump_first.assign(clumps, 0);
  grid.clump_count.assign(clumps, 0);
  ClumpId last_started = 0;
  for (std::size_t e = 0; e < owner.size(); ++e) {
    const ClumpId o = owner[e];
    if (o >= clumps) return false;
    if (grid.clump_count[o] == 0) {
      if (o < last_started) return false;
      grid.clump_first[o] = static_cast<ElementId>(e);
      last_started = o;
    } else if (grid.clump_first[o] + grid.clump_count[o] != e) {
      return false;
    }
    ++grid.clump_count[o];
  }
  return true;
}

constexpr std::size_t kClumpChunk = 512;

// Clumps whose bounds are far beyond the rest's (a few fast ones, whose margins
// cover many steps of flight) would size every cell for themselves. At most
// kMaxOversize clumps, and only those beyond 1.5 times the bound of the largest
// clump that stays in the cells, are left out of them and searched against
// every clump instead. Flags them in `oversize` (by position in `bounds`).
constexpr std::size_t kMaxOversize = 32;

void flag_oversize(const std::vector<double>& bounds, std::vector<std::uint8_t>& oversize) {
  oversize.assign(bounds.size(), 0);
  const std::size_t most = std::min(kMaxOversize, bounds.size() / 16);
  if (most == 0) return;
  std::vector<double> sorted(bounds);
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(most), sorted.end(), std::greater<>());
  const double limit = 1.5 * sorted[most];
  for (std::size_t k = 0; k < bounds.size(); ++k) oversize[k] = bounds[k] > limit;
}

// The image shifts s that bring b's stored centre within `reach` of a's:
// visit(s) for each, brute force over the periods crossed.
template <class Visit>
void for_each_image_within(const PeriodicBox& box, const Vec3& a, const Vec3& b, double reach, Visit&& visit) {
  std::array<int, 3> lo{}, hi{};
  for (int k = 0; k < 3; ++k)
    if (box.periodic[k]) {
      const double d = a[k] - b[k];
      lo[k] = static_cast<int>(std::ceil((d - reach) / box.length(k)));
      hi[k] = static_cast<int>(std::floor((d + reach) / box.length(k)));
    }
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) {
        const Image s(x, y, z);
        if ((b + box.offset(s) - a).squaredNorm() < reach * reach) visit(s);
      }
}

}  // namespace

bool search_by_clump(const Executor& exec, const NeighborInput& in, const PeriodicBox& box, double skin, CellGrid& grid,
                     CandidateRows& rows) {
  const std::size_t n = in.position.size();
  const std::size_t clumps = in.clump_image.size();
  if (!clump_ranges(in.owner, clumps, grid)) return false;

  // Bounding spheres of the clumps that have elements, about their centroids
  // in stored coordinates (a clump's elements are placed together, unwrapped).
  grid.clump_centre.assign(clumps, Vec3::Zero());
  grid.clump_bound.assign(clumps, 0.0);
  grid.clump_id.clear();
  for (std::size_t c = 0; c < clumps; ++c)
    if (grid.clump_count[c] > 0) grid.clump_id.push_back(static_cast<ClumpId>(c));
  exec.for_range(grid.clump_id.size(), kClumpChunk, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      const ClumpId c = grid.clump_id[k];
      const ElementId first = grid.clump_first[c];
      const ElementId last = first + grid.clump_count[c];
      Vec3 centre = Vec3::Zero();
      for (ElementId j = first; j < last; ++j) centre += in.position[j];
      centre /= static_cast<double>(grid.clump_count[c]);
      double bound = 0.0;
      for (ElementId j = first; j < last; ++j) bound = std::max(bound, (in.position[j] - centre).norm() + in.radius[j]);
      grid.clump_centre[c] = centre;
      // A hair of margin: the bound must hold despite rounding.
      grid.clump_bound[c] = bound * (1.0 + 1e-12);
    }
  });
  std::vector<double> all_bounds(grid.clump_id.size());
  for (std::size_t k = 0; k < grid.clump_id.size(); ++k) all_bounds[k] = grid.clump_bound[grid.clump_id[k]];
  std::vector<std::uint8_t> oversize;
  flag_oversize(all_bounds, oversize);
  // The clumps in the cells, in clump id order.
  std::vector<ClumpId> binned_id;
  std::vector<Vec3> centres;
  std::vector<double> bounds;
  double max_bound = 0.0;
  for (std::size_t k = 0; k < grid.clump_id.size(); ++k) {
    if (oversize[k]) continue;
    binned_id.push_back(grid.clump_id[k]);
    centres.push_back(grid.clump_centre[grid.clump_id[k]]);
    bounds.push_back(all_bounds[k]);
    max_bound = std::max(max_bound, all_bounds[k]);
  }
  CellBins& bins = grid.clump_bins;
  bin_elements(NeighborInput{centres, bounds, binned_id, in.clump_image}, box, 2.0 * max_bound + skin, bins);

  // The later clumps near each clump (higher id, so elements of higher id:
  // rows hold only j > i), with the image shift that brings the nearby one's
  // stored positions next to this one's. A cell holds its clumps in id order,
  // so each cell's scan starts past this clump's id.
  const std::size_t binned = binned_id.size();
  const std::size_t clump_chunks = (binned + kClumpChunk - 1) / kClumpChunk;
  std::vector<std::vector<CellGrid::Near>> near(clump_chunks);
  grid.near_start.assign(clumps + 1, 0);
  exec.for_each(clump_chunks, 1, [&](std::size_t chunk) {
    std::array<std::vector<AxisStep>, 3> steps;
    const std::size_t end = std::min(binned, (chunk + 1) * kClumpChunk);
    for (std::size_t k = chunk * kClumpChunk; k < end; ++k) {
      const ClumpId a = binned_id[k];
      const Vec3 xa = centres[k] - box.offset(bins.wrap[k]);
      const std::size_t before = near[chunk].size();
      for_each_cell_within(bins, box, bins.cell_of[k], xa, bounds[k] + max_bound + skin, steps,
                           [&](std::size_t id, const Image& shift, const Vec3& image_shift) {
                             const auto owners = bins.sorted_owner.begin();
                             const std::size_t cell_end = bins.cell_start[id + 1];
                             const auto first_later =
                                 std::upper_bound(owners + bins.cell_start[id], owners + cell_end, a);
                             const auto from = static_cast<std::size_t>(first_later - owners);
                             append_in_reach(
                                 near[chunk], from, cell_end,
                                 [&](std::size_t s) -> CellGrid::Near {
                                   return {bins.sorted_owner[s], shift - bins.wrap[bins.sorted[s]] + bins.wrap[k]};
                                 },
                                 [&](std::size_t s) {
                                   const double reach = bounds[k] + bins.sorted_radius[s] + skin;
                                   return (bins.sorted_position[s] + image_shift - xa).squaredNorm() < reach * reach;
                                 });
                           });
      grid.near_start[a + 1] = static_cast<std::uint32_t>(near[chunk].size() - before);
    }
  });
  // The oversize clumps against every other clump, each pair entered at the
  // lower id (a pair of two oversize clumps from the lower one's pass); a
  // clump's entries from here follow those from the cells.
  std::vector<std::uint32_t> from_cells(grid.near_start.begin() + 1, grid.near_start.end());
  std::vector<std::pair<ClumpId, CellGrid::Near>> extra;
  for (std::size_t k = 0; k < grid.clump_id.size(); ++k) {
    if (!oversize[k]) continue;
    const ClumpId a = grid.clump_id[k];
    for (std::size_t m = 0; m < grid.clump_id.size(); ++m) {
      const ClumpId b = grid.clump_id[m];
      if (b == a) continue;
      if (oversize[m] && b < a) continue;
      for_each_image_within(box, grid.clump_centre[a], grid.clump_centre[b], all_bounds[k] + all_bounds[m] + skin,
                            [&](const Image& s) {
                              if (a < b)
                                extra.push_back({a, {b, s}});
                              else
                                extra.push_back({b, {a, Image(-s)}});
                            });
    }
  }
  std::stable_sort(extra.begin(), extra.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (const auto& e : extra) ++grid.near_start[e.first + 1];
  std::partial_sum(grid.near_start.begin(), grid.near_start.end(), grid.near_start.begin());
  grid.near.resize(grid.near_start[clumps]);
  for (std::size_t chunk = 0; chunk < clump_chunks; ++chunk) {
    // A chunk holds its clumps' entries in bin order, which is clump id order.
    auto from = near[chunk].begin();
    const std::size_t end = std::min(binned, (chunk + 1) * kClumpChunk);
    for (std::size_t k = chunk * kClumpChunk; k < end; ++k) {
      const ClumpId a = binned_id[k];
      std::copy_n(from, from_cells[a], grid.near.begin() + grid.near_start[a]);
      from += from_cells[a];
    }
  }
  for (std::size_t q = 0; q < extra.size();) {
    const ClumpId a = extra[q].first;
    auto to = grid.near.begin() + grid.near_start[a] + from_cells[a];
    for (; q < extra.size() && extra[q].first == a; ++q) *to++ = extra[q].second;
  }

  // Each element against the elements of its clump's nearby clumps that face
  // it. A clump's elements are consecutive, so the elements facing the clump,
  // and their shifted positions and keys, are worked out once per clump (in
  // `facing`), not once per element. A nearby element faces the clump if it is
  // within reach of the clump's bound: an element within reach of one of the
  // clump's elements is (the triangle inequality; the bound's hair of margin
  // covers the rounding), so the others need no test against each element.
  struct FacingElement {
    Vec3 position;  // shifted
    double radius;
    ElementId id;
    std::uint32_t clump;  // its nearby clump's entry in `keys`
  };
  struct NearbyKeys {
    Image key;
    Image shift;
  };
  exec.for_each(rows.found.size(), 1, [&](std::size_t chunk) {
    auto& out = rows.found[chunk];
    auto& lens = rows.row_len[chunk];
    const std::size_t begin = chunk * kCandidateChunk;
    const std::size_t end = std::min(n, begin + kCandidateChunk);
    std::vector<FacingElement> facing;
    std::vector<NearbyKeys> keys;
    std::vector<std::uint32_t> hits;
    ClumpId facing_of = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const ClumpId a = in.owner[i];
      if (i == begin || a != facing_of) {
        facing.clear();
        keys.clear();
        const Vec3 centre_a = grid.clump_centre[a];
        const double bound_a = grid.clump_bound[a];
        for (std::uint32_t q = grid.near_start[a]; q < grid.near_start[a + 1]; ++q) {
          const auto [b, shift] = grid.near[q];
          const Vec3 offset = box.offset(shift);
          const auto entry = static_cast<std::uint32_t>(keys.size());
          const auto shifted = [&](std::size_t j) -> Vec3 { return in.position[j] + offset; };
          append_in_reach(
              facing, grid.clump_first[b], grid.clump_first[b] + grid.clump_count[b],
              [&](std::size_t j) -> FacingElement {
                return {shifted(j), in.radius[j], static_cast<ElementId>(j), entry};
              },
              [&](std::size_t j) {
                const double reach = bound_a + in.radius[j] + skin;
                return (shifted(j) - centre_a).squaredNorm() < reach * reach;
              });
          keys.push_back({image_key(shift, in.clump_image[a], in.clump_image[b]), shift});
        }
        hits.resize(facing.size());
        facing_of = a;
      }
      const Vec3 xi = in.position[i];
      const double radius_i = in.radius[i];
      // As append_in_reach, into a buffer sized once per clump.
      std::size_t count = 0;
      for (std::uint32_t f = 0; f < facing.size(); ++f) {
        const double reach = radius_i + facing[f].radius + skin;
        hits[count] = f;
        count += (facing[f].position - xi).squaredNorm() < reach * reach ? 1 : 0;
      }
      const std::size_t row_begin = out.size();
      for (std::size_t h = 0; h < count; ++h) {
        const FacingElement& j = facing[hits[h]];
        out.push_back({j.id, keys[j.clump].key, keys[j.clump].shift});
      }
      if (count > 1) sort_row(out, row_begin);
      lens[i - begin] = static_cast<ContactId>(count);
    }
  });
  return true;
}

}  // namespace regolith
