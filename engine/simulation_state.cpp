// Simulation's state capture and restore (DynamicState, what checkpoints
// write): the wall slots travel as dense wall-major tables, so a state is the
// same whichever slots the run happened to hold.
#include "engine/simulation.hpp"

#include <algorithm>
#include <string>
#include <utility>

namespace regolith {

DynamicState Simulation::dynamic_state() const {
  if (!initialized_) throw SetupError("dynamic_state: call initialize() first");
  DynamicState out{time_,
                   steps_,
                   rebuilds_,
                   clumps_.position,
                   clumps_.velocity,
                   clumps_.angular_velocity,
                   clumps_.force,
                   clumps_.torque,
                   clumps_.orientation,
                   clumps_.fixed,
                   clumps_.image,
                   elements_.position,
                   elements_.force,
                   elements_.torque,
                   position_at_rebuild_,
                   clump_margin_,
                   contacts_,
                   {},
                   {},
                   {},
                   {},
                   wall_active_,
                   {}};
  // The state holds every (wall, element) slot, wall-major, as checkpoints do.
  DenseWallTables dense = dense_wall_tables(wall_slots_, walls_.size(), elements_.size());
  out.wall_force = std::move(dense.force);
  out.wall_torque = std::move(dense.torque);
  out.wall_spring = std::move(dense.tangential_spring);
  out.wall_rolling = std::move(dense.rolling_torque);
  for (const Wall& w : walls_) out.wall_remove_at.push_back(w.remove_at);
  return out;
}

void Simulation::restore_dynamic_state(DynamicState s) {
  if (!initialized_) throw SetupError("restore_dynamic_state: call initialize() first");
  const std::size_t nc = clumps_.size();
  const std::size_t ne = elements_.size();
  const std::size_t nw = walls_.size() * ne;
  const bool fits = s.clump_position.size() == nc && s.clump_velocity.size() == nc &&
                    s.clump_angular_velocity.size() == nc && s.clump_force.size() == nc &&
                    s.clump_torque.size() == nc && s.clump_orientation.size() == nc && s.clump_fixed.size() == nc &&
                    s.clump_image.size() == nc && s.element_position.size() == ne && s.element_force.size() == ne &&
                    s.element_torque.size() == ne && s.position_at_rebuild.size() == ne &&
                    s.clump_margin.size() == nc && s.wall_force.size() == nw && s.wall_torque.size() == nw &&
                    s.wall_spring.size() == nw && s.wall_active.size() == walls_.size() &&
                    s.wall_remove_at.size() == walls_.size() && s.contacts.row_start.size() == ne + 1;
  if (!fits)
    throw SetupError("restore_dynamic_state: the state has " + std::to_string(s.clump_position.size()) +
                     " clumps and " + std::to_string(s.element_position.size()) + " elements; this system has " +
                     std::to_string(nc) + " and " + std::to_string(ne));
  time_ = s.time;
  steps_ = s.steps;
  rebuilds_ = s.rebuilds;
  clumps_.position = std::move(s.clump_position);
  clumps_.velocity = std::move(s.clump_velocity);
  clumps_.angular_velocity = std::move(s.clump_angular_velocity);
  clumps_.force = std::move(s.clump_force);
  clumps_.torque = std::move(s.clump_torque);
  clumps_.orientation = std::move(s.clump_orientation);
  clumps_.fixed = std::move(s.clump_fixed);
  clumps_.image = std::move(s.clump_image);
  elements_.position = std::move(s.element_position);
  elements_.force = std::move(s.element_force);
  elements_.torque = std::move(s.element_torque);
  position_at_rebuild_ = std::move(s.position_at_rebuild);
  clump_margin_ = std::move(s.clump_margin);
  reach_radius_.clear();  // only the rebuild reads it
  contacts_ = std::move(s.contacts);
  const bool pairs_fit =
      contacts_.second.size() == contacts_.size() && contacts_.row_start.size() == ne + 1 &&
      contacts_.row_start.back() == contacts_.size() &&
      std::all_of(contacts_.second.begin(), contacts_.second.end(), [ne](ElementId j) { return j < ne; });
  if (!pairs_fit) throw SetupError("restore_dynamic_state: the contact list names elements this system does not have");
  // The column index is derived from the pairs: rebuilt here, whatever the state
  // carried.
  contacts_.index_columns();
  // A state may carry a rolling-torque column its model does not keep (a
  // checkpoint holds whole histories), or lack one it keeps (zero then).
  const bool keeps = model_->keeps_rolling_torque;
  if (!keeps)
    contacts_.rolling_torque.clear();
  else if (contacts_.rolling_torque.size() != contacts_.size())
    contacts_.rolling_torque.assign(contacts_.size(), Vec3::Zero());
  contacts_.keeps_rolling_torque = keeps;
  contacts_.period = box_.periods();
  // The dense wall slots as a full list, each slot live unless all zero; the
  // build then keeps those and the ones near their walls, as a rebuild would.
  const WallSlotList all = wall_slots_of_dense(DenseWallTables{std::move(s.wall_force), std::move(s.wall_torque),
                                                               std::move(s.wall_spring), std::move(s.wall_rolling)},
                                               walls_.size(), ne, keeps);
  build_wall_slot_list(exec_, walls_,
                       WallSlotInput{position_at_rebuild_, elements_.radius, elements_.owner, clump_margin_}, all,
                       wall_slots_);
  spare_wall_slots_ = WallSlotList{};
  spare_wall_slots_.keeps_rolling_torque = keeps;
  wall_active_ = std::move(s.wall_active);
  for (std::size_t w = 0; w < walls_.size(); ++w) walls_[w].remove_at = s.wall_remove_at[w];
}

}  // namespace regolith
