// The candidate search over cells of elements: each element against the
// elements of the cells around its own, cells sized for the largest element.
#include "kernels/candidate_search.hpp"

namespace regolith {

void search_by_element(const Executor& exec, const NeighborInput& in, const PeriodicBox& box, double skin,
                       double max_radius, CellGrid& grid, CandidateRows& rows) {
  const std::size_t n = in.position.size();
  bin_elements(in, box, 2.0 * max_radius + skin, grid);
  exec.for_each(rows.found.size(), 1, [&](std::size_t chunk) {
    auto& out = rows.found[chunk];
    auto& lens = rows.row_len[chunk];
    std::array<std::vector<AxisStep>, 3> steps;
    const std::size_t begin = chunk * kCandidateChunk;
    const std::size_t end = std::min(n, begin + kCandidateChunk);
    for (std::size_t i = begin; i < end; ++i) {
      const Vec3 xi = in.position[i] - box.offset(grid.wrap[i]);
      const ClumpId owner_i = in.owner[i];
      const double radius_i = in.radius[i];
      const std::size_t row_begin = out.size();
      for_each_cell_within(grid, box, grid.cell_of[i], xi, radius_i + max_radius + skin, steps,
                           [&](std::size_t id, const Image& shift, const Vec3& image_shift) {
                             // A cell's elements are in id order: start past those with j <= i.
                             const auto cell_begin = grid.sorted.begin() + grid.cell_start[id];
                             const auto cell_end = grid.sorted.begin() + grid.cell_start[id + 1];
                             const auto first_after = std::upper_bound(cell_begin, cell_end, static_cast<ElementId>(i));
                             for (auto s = static_cast<std::size_t>(first_after - grid.sorted.begin());
                                  s < grid.cell_start[id + 1]; ++s) {
                               const ElementId j = grid.sorted[s];
                               if (grid.sorted_owner[s] == owner_i) continue;
                               const Vec3 xj = grid.sorted_position[s] + image_shift;
                               const double reach = radius_i + grid.sorted_radius[s] + skin;
                               if ((xj - xi).squaredNorm() >= reach * reach) continue;
                               // Offset applied to the stored (not wrapped) positions, and the
                               // same shift in unwrapped coordinates as the history key.
                               const Image stored_shift = shift - grid.wrap[j] + grid.wrap[i];
                               const Image key =
                                   image_key(stored_shift, in.clump_image[owner_i], in.clump_image[in.owner[j]]);
                               out.push_back({j, key, stored_shift});
                             }
                           });
      sort_row(out, row_begin);
      lens[i - begin] = static_cast<ContactId>(out.size() - row_begin);
    }
  });
}

}  // namespace regolith
