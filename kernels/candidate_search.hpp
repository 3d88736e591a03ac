// The candidate-pair search behind build_contact_list. For each element i it
// finds every (j > i, periodic image) of another clump whose gap is below the
// cut-off, each row sorted by (j, image key), in fixed chunks of elements so
// the result is the same for any thread count. Two searches give the same rows:
// one over cells of elements; one over cells of the clumps' bounding spheres,
// which then tests only the elements of nearby clumps. The second does far
// fewer distance tests when clumps hold many elements and the cells must be
// sized for the largest element of a polydisperse library.
#pragma once

#include "kernels/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace regolith {

struct Candidate {
  ElementId second;
  Image key;    // image shift in unwrapped coordinates: the history key
  Image shift;  // periods added to the stored position of `second` (PeriodicBox::offset)
};

/// Fixed chunks of elements, each searched whole by one task.
constexpr std::size_t kCandidateChunk = 2048;

/// Per chunk: the candidates of its elements in row order, and each row's length.
struct CandidateRows {
  std::vector<std::vector<Candidate>> found;
  std::vector<std::vector<ContactId>> row_len;
};

inline bool key_less(ElementId a_second, const Image& a_key, ElementId b_second, const Image& b_key) {
  if (a_second != b_second) return a_second < b_second;
  for (int k = 0; k < 3; ++k)
    if (a_key[k] != b_key[k]) return a_key[k] < b_key[k];
  return false;
}

inline void sort_row(std::vector<Candidate>& out, std::size_t row_begin) {
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(row_begin), out.end(),
            [](const Candidate& a, const Candidate& b) { return key_less(a.second, a.key, b.second, b.key); });
}

/// One neighbour-cell offset along one axis, as seen from one point.
struct AxisStep {
  int cell;       // the cell's index along the axis
  int shift;      // periods crossed to reach it
  double gap2;    // squared distance from the point to the cell's slab
  double offset;  // shift * box length along the axis
};

/// Calls visit(cell id, shift, image offset) for each cell of `bins` that may
/// hold a point within `reach` of x, where x lies in (or is clamped into) the
/// cell `home`. The bound is the distance from x to the cell: elements clamped
/// into an edge cell lie beyond its outer face, further still. `steps` is
/// scratch. Neighbour cells are wrapped by steps of one period rather than by
/// integer division: this runs for every element and its 27 (or more) cells.
template <class Visit>
void for_each_cell_within(const CellBins& bins, const PeriodicBox& box, CellId home, const Vec3& x, double reach,
                          std::array<std::vector<AxisStep>, 3>& steps, Visit&& visit) {
  const std::array<int, 3> c{static_cast<int>(home % bins.dims[0]),
                             static_cast<int>((home / bins.dims[0]) % bins.dims[1]),
                             static_cast<int>(home / (static_cast<std::size_t>(bins.dims[0]) * bins.dims[1]))};
  const double reach2 = reach * reach;
  for (int a = 0; a < 3; ++a) {
    steps[a].clear();
    for (int o = -bins.reach[a]; o <= bins.reach[a]; ++o) {
      double g = 0.0;
      if (o != 0) {
        const double cell_lo = bins.origin[a] + c[a] * bins.cell_size[a];
        const double to_face = o < 0 ? x[a] - cell_lo : cell_lo + bins.cell_size[a] - x[a];
        g = std::max(0.0, to_face) + (std::abs(o) - 1) * bins.cell_size[a];
      }
      if (g * g >= reach2) continue;
      int cell = c[a] + o;
      int shift = 0;
      if (box.periodic[a]) {
        const int d = bins.dims[a];
        while (cell < 0) cell += d, --shift;
        while (cell >= d) cell -= d, ++shift;
      } else if (cell < 0 || cell >= bins.dims[a]) {
        continue;
      }
      steps[a].push_back({cell, shift, g * g, box.periodic[a] ? shift * box.length(a) : 0.0});
    }
  }
  for (const AxisStep& z : steps[2])
    for (const AxisStep& y : steps[1]) {
      const double gyz2 = z.gap2 + y.gap2;
      if (gyz2 >= reach2) continue;
      const std::size_t zy = (static_cast<std::size_t>(z.cell) * bins.dims[1] + y.cell) * bins.dims[0];
      for (const AxisStep& xs : steps[0]) {
        if (gyz2 + xs.gap2 >= reach2) continue;
        visit(zy + xs.cell, Image(xs.shift, y.shift, z.shift), Vec3(xs.offset, y.offset, z.offset));
      }
    }
}

/// Over cells of elements (any grouping of elements into clumps).
void search_by_element(const Executor& exec, const NeighborInput& in, const PeriodicBox& box, double skin,
                       double max_radius, CellGrid& grid, CandidateRows& rows);

/// Over cells of clumps' bounding spheres. Returns false, searching nothing,
/// when some clump's elements are not contiguous in id.
bool search_by_clump(const Executor& exec, const NeighborInput& in, const PeriodicBox& box, double skin, CellGrid& grid,
                     CandidateRows& rows);

}  // namespace regolith
