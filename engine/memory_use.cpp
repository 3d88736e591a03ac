// Simulation::memory_use, apart from the stepping code it has nothing to do with.
#include "engine/memory_use.hpp"

#include "engine/simulation.hpp"

namespace regolith {

namespace {

std::size_t contact_bytes(const ContactStore& c) {
  return reserved_bytes(c.first, c.second, c.image_shift, c.tangential_spring, c.rolling_torque, c.row_start,
                        c.column_start, c.column_pairs, c.force_on_first, c.torque_on_second, c.slots_live);
}

std::size_t wall_slot_bytes(const WallSlotList& w) {
  return reserved_bytes(w.start, w.wall, w.force, w.torque, w.tangential_spring, w.rolling_torque, w.live);
}

}  // namespace

MemoryUse Simulation::memory_use() const {
  MemoryUse m;
  const ElementStore& e = elements_;
  m.elements = reserved_bytes(e.position, e.radius, e.owner, e.body_offset, e.force, e.torque, e.record,
                              position_at_rebuild_, reach_radius_);
  const ClumpStore& c = clumps_;
  m.clumps =
      reserved_bytes(c.position, c.orientation, c.velocity, c.angular_velocity, c.mass, c.inertia, c.inverse_inertia,
                     c.force, c.torque, c.fixed, c.shape, c.first_element, c.element_count, c.image, clump_margin_);
  m.walls = wall_slot_bytes(wall_slots_) + wall_slot_bytes(spare_wall_slots_) + reserved_bytes(wall_active_);
  m.contacts = contact_bytes(contacts_);
  m.spare_contacts = previous_history_.reserved();
  m.grid = grid_.reserved();
  return m;
}

}  // namespace regolith
