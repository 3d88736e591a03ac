// Deterministic reductions: pair and wall slots to per-element force and torque
// (fixed order: the element's row, then its column, then walls in order), then
// elements to per-clump force and torque about the centre of mass. No atomics;
// bitwise identical for any thread count.
#pragma once

#include "engine/contact_store.hpp"
#include "engine/parallel.hpp"

#include <cstdint>
#include <span>

namespace regolith {

struct WallForces {
  std::span<const Vec3> force;  // wall-major: slot w * elements + e
  std::span<const Vec3> torque;
  std::span<const std::uint8_t> active;  // per wall
};

void reduce_to_elements(const Executor& exec, const ContactStore& contacts, const WallForces& walls,
                        std::span<Vec3> element_force, std::span<Vec3> element_torque);

struct ClumpRanges {
  std::span<const ElementId> first_element;
  std::span<const std::uint32_t> element_count;
};

void reduce_to_clumps(const Executor& exec, std::span<const Vec3> element_position, std::span<const Vec3> element_force,
                      std::span<const Vec3> element_torque, std::span<const Vec3> clump_position,
                      const ClumpRanges& ranges, std::span<Vec3> clump_force, std::span<Vec3> clump_torque);

}  // namespace regolith
