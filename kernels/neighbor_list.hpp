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

/// Points (elements, or clumps' bounding spheres) binned into a uniform grid.
struct CellBins {
  Vec3 origin = Vec3::Zero();
  Vec3 cell_size = Vec3::Ones();
  std::array<int, 3> dims{1, 1, 1};
  std::array<int, 3> reach{1, 1, 1};      // neighbour-cell offsets searched per axis
  std::vector<CellId> cell_of;            // per point
  std::vector<Image> wrap;                // per point: periods subtracted to bin it
  std::vector<std::uint32_t> cell_start;  // per cell + 1
  std::vector<ElementId> sorted;          // point ids, by cell then id
  // Copies in `sorted` order, so the candidate search reads each cell's
  // points contiguously instead of gathering them by id.
  std::vector<Vec3> sorted_position;  // wrapped into the box
  std::vector<double> sorted_radius;
  std::vector<ClumpId> sorted_owner;
};

/// Scratch of the contact search, kept between rebuilds to avoid reallocation:
/// the element bins, and for clumps of several elements their bounding spheres
/// and the bins of those.
struct CellGrid : CellBins {
  CellBins clump_bins;
  std::vector<ElementId> clump_first;  // per clump: its elements are [first, first + count)
  std::vector<std::uint32_t> clump_count;
  std::vector<Vec3> clump_centre;  // bounding sphere, stored (unwrapped) coordinates
  std::vector<double> clump_bound;
  std::vector<ClumpId> clump_id;          // 0, 1, 2, ... (the bins' owners)
  std::vector<std::uint32_t> near_start;  // per clump + 1: its nearby clumps in `near`
  struct Near {
    ClumpId clump;
    Image shift;  // applied to the nearby clump's stored positions
  };
  std::vector<Near> near;

  /// Bytes reserved by all of the above.
  std::size_t reserved() const;
};

/// Bins elements into cells no smaller than min_cell_size.
void bin_elements(const NeighborInput& in, const PeriodicBox& box, double min_cell_size, CellBins& grid);

/// A pair's image key: its image shift in unwrapped coordinates, the shift
/// plus the periods its first element's clump has been wrapped by, less those
/// of its second's. Invariant when a clump is wrapped back into the box, so it
/// keys history together with the element ids (a pair touching directly and
/// through an image at once holds two contacts with two histories). The list
/// keeps no key: it follows from the shift and the clumps' image counts as
/// they were when the list was built; the searches key their candidates by
/// the same formula, from the shift before it is narrowed to bytes.
inline Image image_key(const Image& shift, const Image& first_clump_image, const Image& second_clump_image) {
  return shift - second_clump_image + first_clump_image;
}
inline Image image_key(const ImageShift& shift, const Image& first_clump_image, const Image& second_clump_image) {
  return image_key(Image(shift[0], shift[1], shift[2]), first_clump_image, second_clump_image);
}

/// The pairs of a contact list that carry history, as much as the merge of the
/// next build reads: rows, second ids, image keys and histories.
struct PairHistory {
  std::vector<ContactId> row_start;
  std::vector<ElementId> second;
  std::vector<Image> image_key;
  std::vector<Vec3> tangential_spring;
  std::vector<Vec3> rolling_torque;  // empty unless keeps_rolling_torque
  bool keeps_rolling_torque = true;

  std::size_t size() const { return second.size(); }
  std::size_t reserved() const;
};

/// The pairs of `list` that carry history (a tangential spring or a rolling
/// torque other than zero) copied into `history`, their image keys from
/// `owner` and `clump_image`, which must be those the list was built with (take
/// the copy before wrapping clumps back into the box). A pair left out
/// would merge to zeros anyway, so a list built from `history` gets the same
/// history as one built from the whole list, for a fraction of its memory.
void keep_pairs_with_history(const Executor& exec, const ContactStore& list, std::span<const ClumpId> owner,
                             std::span<const Image> clump_image, PairHistory& history);

/// Builds `fresh` from the current positions: all pairs with a gap below `skin`,
/// history copied from `previous` where (first, second, image key) matches.
void build_contact_list(const Executor& exec, const NeighborInput& in, const PeriodicBox& box, double skin,
                        CellGrid& grid, const PairHistory& previous, ContactStore& fresh);

}  // namespace regolith
