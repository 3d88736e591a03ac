// Read-only spans of element and clump state that the force kernels need. Plain
// views over the engine's structure-of-arrays stores: kernels never see the
// stores themselves.
#pragma once

#include "engine/element_store.hpp"
#include "engine/types.hpp"

#include <cstdint>
#include <span>

namespace regolith {

/// Each clump's elements, contiguous and in clump order: clump c owns elements
/// [first_element[c], first_element[c] + element_count[c]), so its pairs'
/// rows are one run of the contact list.
struct ClumpRanges {
  std::span<const ElementId> first_element;
  std::span<const std::uint32_t> element_count;
};

struct BodyView {
  std::span<const Vec3> element_position;
  std::span<const double> element_radius;
  std::span<const ClumpId> element_owner;
  std::span<const Vec3> clump_position;
  std::span<const Vec3> clump_velocity;
  std::span<const Vec3> clump_angular_velocity;
  /// The elements' records (engine/element_store.hpp), current for this state,
  /// or empty: the batched pair pass reads them where it has them, and the
  /// arrays above otherwise.
  std::span<const ElementRecord> element_record = {};

  /// Whether the view has a record for every element.
  bool has_element_records() const { return element_record.size() == element_position.size(); }

  /// Velocity of the material point at world position p of the clump owning e,
  /// where arm = p - clump centre.
  Vec3 point_velocity(ElementId e, const Vec3& arm) const {
    const ClumpId c = element_owner[e];
    return clump_velocity[c] + clump_angular_velocity[c].cross(arm);
  }
  /// Vector from the owner's centre of mass to the element centre.
  Vec3 element_arm(ElementId e) const { return element_position[e] - clump_position[element_owner[e]]; }
};

}  // namespace regolith
