// Wall contact slots, kept only for the elements that may touch a wall before
// the next rebuild: a slot holds one element's force, torque and history against
// one wall. Built at each contact-list rebuild, element-major and in wall order,
// so the sums add an element's wall contacts in the same fixed order as a dense
// table would; history moves to the new list by a merge on (element, wall). A
// bed of N elements next to a floor and two side walls holds slots for the few
// layers near them instead of 3 N.
#pragma once

#include "engine/parallel.hpp"
#include "engine/types.hpp"
#include "kernels/wall.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace regolith {

/// A view of the slots. Element e's slots are [start[e], start[e+1]); slot k
/// belongs to wall[k]. live[k] is 0 when the slot is known to be zero (the
/// element was apart from the wall at its last evaluation). rolling_torque is
/// empty unless the contact model keeps one.
struct WallSlots {
  std::span<const std::uint32_t> start;
  std::span<const std::uint32_t> wall;
  std::span<Vec3> force;
  std::span<Vec3> torque;
  std::span<Vec3> tangential_spring;
  std::span<Vec3> rolling_torque;
  std::span<std::uint8_t> live;
};

struct WallSlotList {
  std::vector<std::uint32_t> start;  // per element, and one past the last
  std::vector<std::uint32_t> wall;
  std::vector<Vec3> force, torque, tangential_spring, rolling_torque;
  std::vector<std::uint8_t> live;
  bool keeps_rolling_torque = true;

  std::size_t size() const { return wall.size(); }
  WallSlots view() { return {start, wall, force, torque, tangential_spring, rolling_torque, live}; }
};

/// Where each element stands at the rebuild, and how far it may move before the
/// next one: element e moves less than 2 clump_margin[owner[e]].
struct WallSlotInput {
  std::span<const Vec3> position;
  std::span<const double> radius;
  std::span<const ClumpId> owner;
  std::span<const double> clump_margin;
};

/// Fills `fresh` with a slot for each (element, wall) whose element may touch
/// the wall before the next rebuild, or whose slot in `previous` is live (it may
/// hold history); those slots keep their contents from `previous`, new ones
/// start at zero and known zero. `previous` may be empty (no slots yet).
void build_wall_slot_list(const Executor& exec, std::span<const Wall> walls, const WallSlotInput& in,
                          const WallSlotList& previous, WallSlotList& fresh);

/// The dense tables of a state or checkpoint: one entry per (wall, element),
/// wall-major (entry w * elements + e), zero where the element has no slot.
/// rolling_torque is empty where the model keeps none.
struct DenseWallTables {
  std::vector<Vec3> force, torque, tangential_spring, rolling_torque;
};

/// The slots written out as dense tables for `walls` walls and `elements` elements.
DenseWallTables dense_wall_tables(const WallSlotList& slots, std::size_t walls, std::size_t elements);

/// Every (element, wall) of dense tables as a slot, live unless all its entries
/// are zero: the `previous` a rebuild of the slots from a state starts from.
/// A rolling_torque table of another size (none given) reads as zeros.
WallSlotList wall_slots_of_dense(const DenseWallTables& dense, std::size_t walls, std::size_t elements,
                                 bool keeps_rolling_torque);

}  // namespace regolith
