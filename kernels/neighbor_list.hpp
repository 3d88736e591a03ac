// Contact detection: a uniform cell grid with elements counting-sorted by cell,
// candidate pairs from neighbouring cells within a Verlet skin, pairs inside one
// clump excluded, periodic images along any axis (including boxes thinner than
// the cut-off, where a pair can touch directly and through an image at once).
// Contact history is carried from the previous list by merging sorted keys.
#pragma once

#include "engine/contact_store.hpp"
#include "engine/parallel.hpp"
#include "kernels/periodic_box.hpp"

#include <array>
#include <span>
#include <vector>

namespace regolith {

struct NeighborInput {
  std::span<const Vec3> position;
  std::span<const double> radius;
  std::span<const ClumpId> owner;
  std::span<const Image> clump_image;  // indexed by owner
};

/// Scratch and result of binning; kept between rebuilds to avoid reallocation.
struct CellGrid {
  Vec3 origin = Vec3::Zero();
  Vec3 cell_size = Vec3::Ones();
  std::array<int, 3> dims{1, 1, 1};
  std::array<int, 3> reach{1, 1, 1};      // neighbour-cell offsets searched per axis
  std::vector<CellId> cell_of;            // per element
  std::vector<Image> wrap;                // per element: periods subtracted to bin it
  std::vector<std::uint32_t> cell_start;  // per cell + 1
  std::vector<ElementId> sorted;          // element ids, by cell then id
  // Copies in `sorted` order, so the candidate search reads each cell's
  // elements contiguously instead of gathering them by id.
  std::vector<Vec3> sorted_position;  // wrapped into the box
  std::vector<double> sorted_radius;
  std::vector<ClumpId> sorted_owner;
};

/// Bins elements into cells no smaller than min_cell_size.
void bin_elements(const NeighborInput& in, const PeriodicBox& box, double min_cell_size, CellGrid& grid);

/// Builds `fresh` from the current positions: all pairs with a gap below `skin`,
/// history copied from `previous` where (first, second, image_key) matches. Of
/// `previous` only the rows, second ids, image keys and histories are read.
void build_contact_list(const Executor& exec, const NeighborInput& in, const PeriodicBox& box, double skin,
                        CellGrid& grid, const ContactStore& previous, ContactStore& fresh);

}  // namespace regolith
