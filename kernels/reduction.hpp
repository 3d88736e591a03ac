// Deterministic reductions: pair and wall slots to per-element force and torque
// (fixed order: the element's row, then its column, then walls in order), then
// elements to per-clump force and torque about the centre of mass. No atomics;
// bitwise identical for any thread count.
#pragma once

#include "engine/contact_store.hpp"
#include "engine/parallel.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

namespace regolith {

/// The wall slots' outputs (kernels/wall_slot_list.hpp): element e's slots are
/// [start[e], start[e+1]), in wall order; slot k belongs to wall[k].
struct WallForces {
  std::span<const std::uint32_t> start;
  std::span<const std::uint32_t> wall;
  std::span<const Vec3> force;
  std::span<const Vec3> torque;
  std::span<const std::uint8_t> active;  // per wall
};

/// Element e's wall slots of active walls added to f and t, in wall order.
inline void add_element_walls(const WallForces& walls, std::size_t e, Vec3& f, Vec3& t) {
  for (std::uint32_t k = walls.start[e]; k < walls.start[e + 1]; ++k)
    if (walls.active[walls.wall[k]]) {
      f += walls.force[k];
      t += walls.torque[k];
    }
}

/// Force and torque on element e from its row, its column and the active walls,
/// in that fixed order.
inline void sum_element_pairs(const ContactStore& contacts, std::size_t e, Vec3& f, Vec3& t) {
  f = Vec3::Zero();
  t = Vec3::Zero();
  for (ContactId p = contacts.row_start[e]; p < contacts.row_start[e + 1]; ++p) {
    f += contacts.force_on_first[p];
    t += contacts.torque_on_first[p];
  }
  for (ContactId k = contacts.column_start[e]; k < contacts.column_start[e + 1]; ++k) {
    const ContactId p = contacts.column_pairs[k];
    f -= contacts.force_on_first[p];
    t += contacts.torque_on_second[p];
  }
}

inline void sum_element(const ContactStore& contacts, const WallForces& walls, std::size_t e, Vec3& force,
                        Vec3& torque) {
  Vec3 f, t;
  sum_element_pairs(contacts, e, f, t);
  add_element_walls(walls, e, f, t);
  force = f;
  torque = t;
}

/// The fused sums take a clump's elements in blocks of up to this many.
inline constexpr std::uint32_t kSumBlock = 16;

/// sum_element_pairs for the `size` consecutive elements from `block`, into
/// f[k] and t[k]. Their rows, and their columns, are contiguous: one loop over
/// each instead of two per element, whose trip counts (0 to 3 pairs for most
/// elements of a clump, 0 to 6 for spheres) the branch predictor cannot learn.
/// Each element still gets its row pairs, then its column pairs, in list order:
/// the same sums.
inline void sum_block_pairs(const ContactStore& contacts, ElementId block, std::uint32_t size,
                            std::array<Vec3, kSumBlock>& f, std::array<Vec3, kSumBlock>& t) {
  for (std::uint32_t k = 0; k < size; ++k) {
    f[k].setZero();
    t[k].setZero();
  }
  const ContactId row_end = contacts.row_start[block + size];
  for (ContactId p = contacts.row_start[block]; p < row_end; ++p) {
    const std::uint32_t k = contacts.first[p] - block;
    f[k] += contacts.force_on_first[p];
    t[k] += contacts.torque_on_first[p];
  }
  const ContactId column_end = contacts.column_start[block + size];
  for (ContactId q = contacts.column_start[block]; q < column_end; ++q) {
    const ContactId p = contacts.column_pairs[q];
    const std::uint32_t k = contacts.column_element[q] - block;
    f[k] -= contacts.force_on_first[p];
    t[k] += contacts.torque_on_second[p];
  }
}

void reduce_to_elements(const Executor& exec, const ContactStore& contacts, const WallForces& walls,
                        std::span<Vec3> element_force, std::span<Vec3> element_torque);

struct ClumpRanges {
  std::span<const ElementId> first_element;
  std::span<const std::uint32_t> element_count;
};

void reduce_to_clumps(const Executor& exec, std::span<const Vec3> element_position, std::span<const Vec3> element_force,
                      std::span<const Vec3> element_torque, std::span<const Vec3> clump_position,
                      const ClumpRanges& ranges, std::span<Vec3> clump_force, std::span<Vec3> clump_torque);

/// reduce_to_elements and reduce_to_clumps fused in one pass over clumps (the
/// same sums in the same order, so bitwise the same results), then after(c) for
/// each clump once its force and torque are known (e.g. the closing half kick).
/// element_walls(e, f, t), if given, adds element e's wall contacts to f and t in
/// wall order instead of reading the wall slots (the wall pass done in place).
/// element_force and element_torque receive each element's sums unless they are
/// empty: the clump sums do not read them back, so a step whose element sums
/// nobody will read skips writing them.
template <class After, class ElementWalls = std::nullptr_t>
void reduce_to_clumps_fused(const Executor& exec, const ContactStore& contacts, const WallForces& walls,
                            std::span<const Vec3> element_position, std::span<const Vec3> clump_position,
                            const ClumpRanges& ranges, std::span<Vec3> element_force, std::span<Vec3> element_torque,
                            std::span<Vec3> clump_force, std::span<Vec3> clump_torque, After&& after,
                            ElementWalls&& element_walls = nullptr) {
  // Sub-ranges of 256 clumps: a case of a few thousand clumps gives each thread
  // several, so one slow sub-range does not leave the other thread waiting.
  const bool keep_element_sums = !element_force.empty();
  exec.for_range(clump_force.size(), 256, [&](std::size_t begin, std::size_t end) {
    // Elements are summed in blocks of consecutive ids, across clumps (spheres
    // are clumps of one), each block holding the elements up to the range's last.
    const ElementId range_end = ranges.first_element[end - 1] + ranges.element_count[end - 1];
    std::array<Vec3, kSumBlock> fe, te;
    ElementId block = 0;
    std::uint32_t size = 0;
    for (std::size_t c = begin; c < end; ++c) {
      Vec3 f = Vec3::Zero();
      Vec3 t = Vec3::Zero();
      const ElementId first = ranges.first_element[c];
      for (ElementId e = first; e < first + ranges.element_count[c]; ++e) {
        if (e < block || e >= block + size) {
          block = e;
          size = std::min<std::uint32_t>(kSumBlock, std::max(range_end, e + 1) - e);
          sum_block_pairs(contacts, block, size, fe, te);
        }
        const std::uint32_t k = e - block;
        if constexpr (std::is_same_v<std::decay_t<ElementWalls>, std::nullptr_t>) {
          add_element_walls(walls, e, fe[k], te[k]);
        } else {
          element_walls(std::size_t{e}, fe[k], te[k]);
        }
        if (keep_element_sums) {
          element_force[e] = fe[k];
          element_torque[e] = te[k];
        }
        f += fe[k];
        t += (element_position[e] - clump_position[c]).cross(fe[k]) + te[k];
      }
      clump_force[c] = f;
      clump_torque[c] = t;
      after(c);
    }
  });
}

}  // namespace regolith
