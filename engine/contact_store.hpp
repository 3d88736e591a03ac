// Structure-of-arrays store of candidate contacts (element pairs within the
// Verlet cut-off), rebuilt by kernels/neighbor_list and read by the force pass.
// A pair is kept once, with first < second. Rows are contiguous by `first` and
// sorted by (second, image shift) inside a row, which is the order of (second,
// image key) that lets contact history be matched across rebuilds by a merge of
// sorted keys (kernels/neighbor_list.hpp: image_key).
#pragma once

#include "engine/types.hpp"
#include "kernels/contact_law.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace regolith {

/// Periodic images crossed along x, y and z, and a pad byte.
using ImageShift = std::array<std::int8_t, 4>;

struct ContactStore {
  std::vector<ElementId> first;
  std::vector<ElementId> second;
  /// Periods to add to the stored position of `second`, per axis, to get the
  /// image that touches `first` (a byte each: a pair spans a period or two at
  /// most); image_offset(p) is the offset itself.
  std::vector<ImageShift> image_shift;
  /// The box length along each periodic axis, 0 along open ones.
  Vec3 period = Vec3::Zero();
  /// Contact history, one column per quantity: the tangential spring of every
  /// pair, and the rolling torque only where the model keeps one
  /// (`keeps_rolling_torque`; the column is empty otherwise, which saves
  /// 24 bytes per pair in each of the two lists a rebuild holds).
  std::vector<Vec3> tangential_spring;
  std::vector<Vec3> rolling_torque;
  bool keeps_rolling_torque = true;

  /// Pairs whose first element is e: [row_start[e], row_start[e+1]).
  std::vector<ContactId> row_start;
  /// Pairs whose second element is e: column_pairs[column_start[e] .. column_start[e+1]).
  std::vector<ContactId> column_start;
  std::vector<ContactId> column_pairs;

  /// Outputs of the pair pass, one slot per pair, for the column sums: the
  /// force on `first` (second gets minus it) and the torque on second's clump
  /// about the clump's centre of mass, so a clump's sums need neither its
  /// elements' positions nor a pass per element. The torque on first's clump
  /// has no slot: the pair pass sums each clump's rows as it goes (RowSums in
  /// kernels/pair_force_pass.hpp).
  std::vector<Vec3> force_on_first;
  std::vector<Vec3> torque_on_second;
  /// 1 where the pair's outputs or history may hold something other than zero.
  /// Most candidates stay apart for many steps (two thirds of them in a settled
  /// collapse, five sixths in its flow); the pair pass writes an apart pair's
  /// zeros once, when it parts, instead of at every step. Sized with the list;
  /// a list without it (a restored state) is taken as live throughout.
  std::vector<std::uint8_t> slots_live;

  std::size_t size() const { return first.size(); }

  /// column_start and column_pairs from `second`: each element's column lists
  /// its pairs in ascending order, the fixed order of the sums.
  void index_columns();

  /// Added to the stored position of `second`: the value PeriodicBox::offset
  /// gives for the same shift, bit for bit.
  Vec3 image_offset(std::size_t p) const { return offset_of(image_shift[p], period); }
  static Vec3 offset_of(const ImageShift& s, const Vec3& period) {
    return Vec3(s[0] * period[0], s[1] * period[1], s[2] * period[2]);
  }
};

}  // namespace regolith
