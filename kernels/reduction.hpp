// Deterministic reductions: pair and wall slots to per-clump force and torque
// about the centre of mass, in a fixed order (the clump's rows, then its
// columns, then each element's walls in wall order), and per-element sums for
// callers that read them. The rows' part is the pair pass's (RowSums in
// kernels/pair_force_pass.hpp): it sums them as it goes, so that no pair keeps
// a slot for the torque on its first element; the sums here go on from there.
// No atomics; bitwise identical for any thread count.
#pragma once

#include "engine/contact_store.hpp"
#include "engine/parallel.hpp"
#include "kernels/body_view.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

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

/// The column slots of the elements [first, last) (one clump, or one element)
/// added to f and t in column order: the force on `second` is minus the slot's,
/// the torque about second's clump centre is its own slot. A clump's columns are
/// one contiguous run of column entries, whatever its elements.
inline void add_columns_of_elements(const ContactStore& contacts, ElementId first, ElementId last, Vec3& f, Vec3& t) {
  const ContactId column_end = contacts.column_start[last];
  for (ContactId q = contacts.column_start[first]; q < column_end; ++q) {
    const ContactId p = contacts.column_pairs[q];
    f -= contacts.force_on_first[p];
    t += contacts.torque_on_second[p];
  }
}

/// Per clump, the force and torque about its centre of mass from its pairs and
/// walls: on entry clump_force and clump_torque hold the sums of its rows (the
/// pair pass's RowSums), to which its columns (add_columns_of_elements) and then
/// each element's walls are added; then
/// after(c) for each clump once its force and torque are known (e.g. the
/// closing half kick). element_walls(e, f, t), if given, adds element e's wall
/// contacts to f and t in wall order instead of reading the wall slots (the wall
/// pass done in place); it is called for the elements that have slots only.
/// element_force and element_torque, unless empty, hold each element's row sums
/// on entry (torques about its clump's centre) and receive its whole sums (the
/// torque about the element's own centre); the clump sums do not depend on them,
/// so a step whose element sums nobody reads leaves them out.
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
    for (std::size_t c = begin; c < end; ++c) {
      Vec3 f = clump_force[c];
      Vec3 t = clump_torque[c];
      const ElementId first = ranges.first_element[c];
      const ElementId last = first + ranges.element_count[c];
      add_columns_of_elements(contacts, first, last, f, t);
      for (ElementId e = first; e < last; ++e) {
        const bool near_wall = walls.start[e] != walls.start[e + 1];
        if (!near_wall && !keep_element_sums) continue;
        const Vec3 lever = element_position[e] - clump_position[c];
        Vec3 wall_force = Vec3::Zero();
        Vec3 wall_torque = Vec3::Zero();
        if (near_wall) {
          if constexpr (std::is_same_v<std::decay_t<ElementWalls>, std::nullptr_t>) {
            add_element_walls(walls, e, wall_force, wall_torque);
          } else {
            element_walls(std::size_t{e}, wall_force, wall_torque);
          }
          f += wall_force;
          t += lever.cross(wall_force) + wall_torque;
        }
        if (keep_element_sums) {
          // The element's own pairs, their torques moved from the clump's centre to the element's.
          Vec3 pair_force = element_force[e];
          Vec3 pair_torque = element_torque[e];
          add_columns_of_elements(contacts, e, e + 1, pair_force, pair_torque);
          element_force[e] = pair_force + wall_force;
          element_torque[e] = pair_torque - lever.cross(pair_force) + wall_torque;
        }
      }
      clump_force[c] = f;
      clump_torque[c] = t;
      after(c);
    }
  });
}

}  // namespace regolith
