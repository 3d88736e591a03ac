#include "kernels/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace regolith {
namespace {

struct Candidate {
  ElementId second;
  Image key;
  Vec3 offset;
};

// One neighbour-cell offset along one axis, as seen from one element.
struct AxisStep {
  int cell;       // the cell's index along the axis
  int shift;      // periods crossed to reach it
  double gap2;    // squared distance from the element to the cell's slab
  double offset;  // shift * box length along the axis
};

// Sizes a buffer whose every entry the build overwrites. std::vector::resize
// may double the capacity when it grows; this reserves what is needed plus a
// sixteenth, so lists that breathe by a few pairs between rebuilds neither
// reallocate each time nor carry up to twice their size.
template <class T>
void size_for_overwrite(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n) {
    std::vector<T>().swap(v);
    v.reserve(n + n / 16);
  }
  v.resize(n);
}

bool key_less(ElementId a_second, const Image& a_key, ElementId b_second, const Image& b_key) {
  if (a_second != b_second) return a_second < b_second;
  for (int k = 0; k < 3; ++k)
    if (a_key[k] != b_key[k]) return a_key[k] < b_key[k];
  return false;
}

// Fixed chunks so that the concatenation order, and hence the list, is the same
// for any thread count.
constexpr std::size_t kChunk = 2048;

}  // namespace

void bin_elements(const NeighborInput& in, const PeriodicBox& box, double min_cell_size, CellGrid& grid) {
  const std::size_t n = in.position.size();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(std::numeric_limits<double>::lowest());
  for (std::size_t e = 0; e < n; ++e) {
    lo = lo.cwiseMin(in.position[e]);
    hi = hi.cwiseMax(in.position[e]);
  }
  if (n == 0) lo = hi = Vec3::Zero();
  if (!lo.allFinite() || !hi.allFinite())
    throw std::runtime_error("contact detection: an element position is not finite (the run has blown up)");

  // Keep the grid at most a few cells per element, whatever the spread of the
  // elements (a few escaping grains must not allocate a huge empty grid).
  const double max_cells = 8.0 * static_cast<double>(n) + 64.0;
  double cell = min_cell_size;
  for (int attempt = 0; attempt < 64; ++attempt) {
    double total = 1.0;
    for (int a = 0; a < 3; ++a) {
      const double extent = box.periodic[a] ? box.length(a) : hi[a] - lo[a];
      total *= std::max(1.0, std::floor(extent / cell));
    }
    if (total <= max_cells) break;
    cell *= 1.5;
  }
  for (int a = 0; a < 3; ++a) {
    if (box.periodic[a]) {
      const double length = box.length(a);
      grid.origin[a] = box.lo[a];
      grid.dims[a] = std::max(1, static_cast<int>(std::floor(length / cell)));
      grid.cell_size[a] = length / grid.dims[a];
      // A box thinner than the cut-off needs offsets beyond the next image.
      grid.reach[a] = std::max(1, static_cast<int>(std::ceil(min_cell_size / grid.cell_size[a] - 1e-12)));
    } else {
      const double extent = hi[a] - lo[a];
      grid.origin[a] = lo[a];
      grid.dims[a] = std::max(1, static_cast<int>(std::floor(extent / cell)));
      grid.cell_size[a] = std::max(extent / grid.dims[a], cell);
      grid.reach[a] = 1;
    }
  }

  const std::size_t cells = static_cast<std::size_t>(grid.dims[0]) * grid.dims[1] * grid.dims[2];
  grid.cell_of.resize(n);
  grid.wrap.resize(n);
  grid.cell_start.assign(cells + 1, 0);
  for (std::size_t e = 0; e < n; ++e) {
    const Image w = box.wrap_count(in.position[e]);
    const Vec3 x = in.position[e] - box.offset(w);
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a) {
      const int raw = static_cast<int>(std::floor((x[a] - grid.origin[a]) / grid.cell_size[a]));
      c[a] = std::clamp(raw, 0, grid.dims[a] - 1);
    }
    grid.wrap[e] = w;
    grid.cell_of[e] = static_cast<CellId>((static_cast<std::size_t>(c[2]) * grid.dims[1] + c[1]) * grid.dims[0] + c[0]);
    ++grid.cell_start[grid.cell_of[e] + 1];
  }
  std::partial_sum(grid.cell_start.begin(), grid.cell_start.end(), grid.cell_start.begin());
  grid.sorted.resize(n);
  std::vector<std::uint32_t> fill(grid.cell_start.begin(), grid.cell_start.end() - 1);
  for (std::size_t e = 0; e < n; ++e) grid.sorted[fill[grid.cell_of[e]]++] = static_cast<ElementId>(e);
  grid.sorted_position.resize(n);
  grid.sorted_radius.resize(n);
  grid.sorted_owner.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const ElementId e = grid.sorted[s];
    grid.sorted_position[s] = in.position[e] - box.offset(grid.wrap[e]);
    grid.sorted_radius[s] = in.radius[e];
    grid.sorted_owner[s] = in.owner[e];
  }
}

void build_contact_list(const Executor& exec, const NeighborInput& in, const PeriodicBox& box, double skin,
                        CellGrid& grid, const ContactStore& previous, ContactStore& fresh) {
  const std::size_t n = in.position.size();
  if (n >= std::numeric_limits<ElementId>::max())
    throw std::runtime_error("contact detection: too many elements (" + std::to_string(n) + ")");
  double max_radius = 0.0;
  for (double r : in.radius) max_radius = std::max(max_radius, r);
  bin_elements(in, box, 2.0 * max_radius + skin, grid);

  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<std::vector<Candidate>> found(chunks);
  std::vector<std::vector<ContactId>> row_len(chunks);

  exec.for_each(chunks, 1, [&](std::size_t chunk) {
    auto& out = found[chunk];
    auto& lens = row_len[chunk];
    std::array<std::vector<AxisStep>, 3> axis_steps;
    const std::size_t begin = chunk * kChunk;
    const std::size_t end = std::min(n, begin + kChunk);
    lens.assign(end - begin, 0);
    for (std::size_t i = begin; i < end; ++i) {
      const CellId ci = grid.cell_of[i];
      const int cx = static_cast<int>(ci % grid.dims[0]);
      const int cy = static_cast<int>((ci / grid.dims[0]) % grid.dims[1]);
      const int cz = static_cast<int>(ci / (static_cast<std::size_t>(grid.dims[0]) * grid.dims[1]));
      const std::array<int, 3> c{cx, cy, cz};
      const Vec3 xi = in.position[i] - box.offset(grid.wrap[i]);
      const ClumpId owner_i = in.owner[i];
      const double radius_i = in.radius[i];
      const std::size_t row_begin = out.size();
      // Distance from xi to the neighbour cell at offset o along axis a: a lower
      // bound for any element binned there (elements clamped into an edge cell
      // lie beyond its outer face, further still). Cells out of reach of xi are
      // skipped without reading their elements.
      auto gap = [&](int a, int o) {
        if (o == 0) return 0.0;
        const double cell_lo = grid.origin[a] + c[a] * grid.cell_size[a];
        const double to_face = o < 0 ? xi[a] - cell_lo : cell_lo + grid.cell_size[a] - xi[a];
        return std::max(0.0, to_face) + (std::abs(o) - 1) * grid.cell_size[a];
      };
      const double reach_any = radius_i + max_radius + skin;
      const double reach_any2 = reach_any * reach_any;
      // Per axis, the neighbour cells within reach: index, periodic shift and
      // the squared lower bound on the distance. Wrapping by steps of one
      // period instead of integer division keeps this cheap: it runs for every
      // element and its 27 (or more) neighbour cells.
      for (int a = 0; a < 3; ++a) {
        auto& steps = axis_steps[a];
        steps.clear();
        for (int o = -grid.reach[a]; o <= grid.reach[a]; ++o) {
          const double g = gap(a, o);
          if (g * g >= reach_any2) continue;
          int cell = c[a] + o;
          int shift = 0;
          if (box.periodic[a]) {
            const int d = grid.dims[a];
            while (cell < 0) cell += d, --shift;
            while (cell >= d) cell -= d, ++shift;
          } else if (cell < 0 || cell >= grid.dims[a]) {
            continue;
          }
          steps.push_back({cell, shift, g * g, box.periodic[a] ? shift * box.length(a) : 0.0});
        }
      }
      for (const AxisStep& z : axis_steps[2]) {
        for (const AxisStep& y : axis_steps[1]) {
          const double gyz2 = z.gap2 + y.gap2;
          if (gyz2 >= reach_any2) continue;
          const std::size_t zy = (static_cast<std::size_t>(z.cell) * grid.dims[1] + y.cell) * grid.dims[0];
          for (const AxisStep& x : axis_steps[0]) {
            if (gyz2 + x.gap2 >= reach_any2) continue;
            const std::size_t id = zy + x.cell;
            const Image shift(x.shift, y.shift, z.shift);
            const Vec3 image_shift(x.offset, y.offset, z.offset);
            // A cell's elements are in id order: start past those with j <= i.
            const auto cell_begin = grid.sorted.begin() + grid.cell_start[id];
            const auto cell_end = grid.sorted.begin() + grid.cell_start[id + 1];
            const auto first_after = std::upper_bound(cell_begin, cell_end, static_cast<ElementId>(i));
            for (auto s = static_cast<std::size_t>(first_after - grid.sorted.begin()); s < grid.cell_start[id + 1];
                 ++s) {
              const ElementId j = grid.sorted[s];
              if (grid.sorted_owner[s] == owner_i) continue;
              const Vec3 xj = grid.sorted_position[s] + image_shift;
              const double reach = radius_i + grid.sorted_radius[s] + skin;
              if ((xj - xi).squaredNorm() >= reach * reach) continue;
              // Offset applied to the stored (not wrapped) positions, and the
              // same shift in unwrapped coordinates as the history key.
              const Image stored_shift = shift - grid.wrap[j] + grid.wrap[i];
              const Image key = stored_shift - in.clump_image[in.owner[j]] + in.clump_image[owner_i];
              out.push_back({j, key, box.offset(stored_shift)});
            }
          }
        }
      }
      std::sort(out.begin() + static_cast<std::ptrdiff_t>(row_begin), out.end(),
                [](const Candidate& a, const Candidate& b) { return key_less(a.second, a.key, b.second, b.key); });
      lens[i - begin] = static_cast<ContactId>(out.size() - row_begin);
    }
  });

  // Row offsets, then copy each chunk to its place.
  fresh.row_start.assign(n + 1, 0);
  for (std::size_t chunk = 0; chunk < chunks; ++chunk)
    for (std::size_t k = 0; k < row_len[chunk].size(); ++k) fresh.row_start[chunk * kChunk + k + 1] = row_len[chunk][k];
  std::partial_sum(fresh.row_start.begin(), fresh.row_start.end(), fresh.row_start.begin());
  const std::size_t pairs = fresh.row_start[n];
  if (pairs >= std::numeric_limits<ContactId>::max())
    throw std::runtime_error("contact detection: too many candidate pairs (" + std::to_string(pairs) + ")");
  size_for_overwrite(fresh.first, pairs);
  size_for_overwrite(fresh.second, pairs);
  size_for_overwrite(fresh.image_offset, pairs);
  size_for_overwrite(fresh.image_key, pairs);
  size_for_overwrite(fresh.history, pairs);
  for (auto* out : {&fresh.force_on_first, &fresh.torque_on_first, &fresh.torque_on_second}) {
    size_for_overwrite(*out, pairs);
    std::fill(out->begin(), out->end(), Vec3::Zero());
  }

  const bool have_previous = previous.row_start.size() == n + 1;
  exec.for_each(chunks, 1, [&](std::size_t chunk) {
    const std::size_t begin = chunk * kChunk;
    const std::size_t end = std::min(n, begin + kChunk);
    std::size_t src = 0;
    for (std::size_t i = begin; i < end; ++i) {
      ContactId old = have_previous ? previous.row_start[i] : 0;
      const ContactId old_end = have_previous ? previous.row_start[i + 1] : 0;
      for (ContactId p = fresh.row_start[i]; p < fresh.row_start[i + 1]; ++p, ++src) {
        const Candidate& c = found[chunk][src];
        fresh.first[p] = static_cast<ElementId>(i);
        fresh.second[p] = c.second;
        fresh.image_offset[p] = c.offset;
        fresh.image_key[p] = c.key;
        // Merge: both rows are sorted by (second, key).
        while (old < old_end && key_less(previous.second[old], previous.image_key[old], c.second, c.key)) ++old;
        const bool same = old < old_end && !key_less(c.second, c.key, previous.second[old], previous.image_key[old]);
        fresh.history[p] = same ? previous.history[old] : ContactHistory{};
      }
    }
  });

  // Transposed index by second element, pairs in ascending order: fixed order
  // for the per-element reduction.
  fresh.column_start.assign(n + 1, 0);
  for (std::size_t p = 0; p < pairs; ++p) ++fresh.column_start[fresh.second[p] + 1];
  std::partial_sum(fresh.column_start.begin(), fresh.column_start.end(), fresh.column_start.begin());
  size_for_overwrite(fresh.column_pairs, pairs);
  std::vector<ContactId> fill(fresh.column_start.begin(), fresh.column_start.end() - 1);
  for (std::size_t p = 0; p < pairs; ++p) fresh.column_pairs[fill[fresh.second[p]]++] = static_cast<ContactId>(p);
}

}  // namespace regolith
