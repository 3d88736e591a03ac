// The engine's entry point for programs that embed regolith: build a system of
// clump templates, clumps and walls, set parameters, initialize (validation,
// first contact list, first forces), step, read state. It composes the stores,
// the contact detector, the force passes and the integrator; the step pipeline
// is the paper's Table 2 (see docs/architecture.md).
#pragma once

#include "engine/clump_store.hpp"
#include "engine/clump_template.hpp"
#include "engine/contact_store.hpp"
#include "engine/element_store.hpp"
#include "engine/memory_use.hpp"
#include "engine/parallel.hpp"
#include "engine/parameters.hpp"
#include "engine/stability.hpp"
#include "engine/step_timings.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/periodic_box.hpp"
#include "kernels/reduction.hpp"
#include "kernels/wall.hpp"
#include "kernels/wall_slot_list.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace regolith {

/// Raised whenever a change to the engine alters the bits of a run from the same
/// inputs (a different order of sums, different rounding); caches of results
/// key on it, so that they never mix runs of two revisions. Since revision 6
/// (positions no longer wrapped at rebuilds) the rebuild schedule is not such a
/// change. Revision 7: bodies with unequal moments rotate by products with the
/// reciprocals of their moments instead of quotients by them. Revision 8: pair
/// torques are taken about the clumps' centres of mass and summed per clump,
/// not per element first. Revision 9: a sphere centred on its clump keeps the
/// orientation it was given, and the kinetic energy and angular momentum of a
/// body with equal moments are taken without its orientation.
inline constexpr int kResultsRevision = 9;

struct ListStaleness;

/// Thrown for a set-up that must not run (bad parameter, unstable time step,
/// overlapping placement); the message names the parameter or the elements.
struct SetupError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ClumpInit {
  Vec3 position = Vec3::Zero();          // centre of mass, m
  Quat orientation = Quat::Identity();   // principal body frame to world
  Vec3 velocity = Vec3::Zero();          // m/s
  Vec3 angular_velocity = Vec3::Zero();  // world frame, rad/s
  bool fixed = false;
};

/// Everything that changes while a simulation runs, exactly as the engine holds
/// it: restoring it into a simulation built from the same set-up continues the
/// run bitwise identically (engine/checkpoint.hpp writes it to a file).
struct DynamicState {
  double time = 0.0;
  std::uint64_t steps = 0;
  std::uint64_t rebuilds = 0;
  std::vector<Vec3> clump_position, clump_velocity, clump_angular_velocity, clump_force, clump_torque;
  std::vector<Quat> clump_orientation;
  std::vector<std::uint8_t> clump_fixed;
  std::vector<Image> clump_image;
  std::vector<Vec3> element_position, element_force, element_torque;
  std::vector<Vec3> position_at_rebuild;
  std::vector<double> clump_margin;  // m, each clump's share of the cut-off at the last rebuild
  ContactStore contacts;
  std::vector<Vec3> wall_force, wall_torque;
  std::vector<Vec3> wall_spring, wall_rolling;  // wall_rolling empty where the model keeps no rolling torque
  std::vector<std::uint8_t> wall_active;
  std::vector<double> wall_remove_at;
};

class Simulation {
 public:
  explicit Simulation(SimulationParams params = {});

  // --- building the system (before initialize) ---
  TemplateId add_template(ClumpTemplate shape);
  ClumpId add_clump(TemplateId shape, const ClumpInit& init);
  std::size_t add_wall(Wall wall);
  void set_periodic(int axis, double lo, double hi);
  /// Receives warnings (e.g. a time step close to the stability limit); the default prints to stderr.
  void set_warning_handler(std::function<void(const std::string&)> handler) { warn_ = std::move(handler); }

  /// Validates everything, builds the first contact list, computes the first forces.
  void initialize();

  // --- running ---
  void step(std::size_t count = 1);
  /// Fixes or frees a clump (a fixed clump keeps zero velocity).
  void set_fixed(ClumpId clump, bool fixed);
  void remove_wall_at(std::size_t wall, double time) { walls_.at(wall).remove_at = time; }

  // --- checkpoints (after initialize) ---
  DynamicState dynamic_state() const;
  /// Throws SetupError if the state does not fit this system (other sizes).
  void restore_dynamic_state(DynamicState state);

  // --- reading state ---
  const SimulationParams& params() const { return params_; }
  double time() const { return time_; }
  std::uint64_t steps_done() const { return steps_; }
  std::uint64_t rebuilds() const { return rebuilds_; }
  /// Wall time spent in step() so far, by part (not restored with a state).
  const StepTimings& step_timings() const { return timings_; }
  const ClumpStore& clumps() const { return clumps_; }
  /// Element forces and torques are those of the last step of the last step()
  /// call: the steps before it skip writing them (nothing in a step reads them).
  const ElementStore& elements() const { return elements_; }
  const ContactStore& contacts() const { return contacts_; }
  const std::vector<ClumpTemplate>& templates() const { return templates_; }
  const std::vector<Wall>& walls() const { return walls_; }
  /// The wall contacts' forces and torques as the sums read them.
  WallForces wall_forces() const {
    return {wall_slots_.start, wall_slots_.wall, wall_slots_.force, wall_slots_.torque, wall_active_};
  }
  const PeriodicBox& periodic_box() const { return box_; }
  const StabilityLimit& stability() const { return stability_; }
  double skin() const { return skin_; }

  double kinetic_energy() const;
  double translational_kinetic_energy(ClumpId c) const;
  double rotational_kinetic_energy(ClumpId c) const;
  Vec3 angular_momentum(ClumpId c) const;  // world frame, about the clump's centre of mass
  /// Pairs exerting a force: overlapping, or held by a cohesive neck.
  std::size_t touching_pairs() const;
  /// Bytes held by the state's arrays, by part.
  MemoryUse memory_use() const;

 private:
  void validate() const;
  /// The list rebuilt, its history carried over; with `wrap_first`, after
  /// wrap_into_box (the history is taken before the wrap, whose image counts
  /// the old list's keys were built with).
  void rebuild_contacts(bool wrap_first = false);
  /// Every clump moved to its image inside the periodic box (image counts kept);
  /// only when one has drifted beyond drift_lo_/drift_hi_, inside a rebuild.
  void wrap_into_box();
  /// Forces at the current state; elapsed is the time since the previous evaluation (what contact springs integrate).
  void compute_forces(double elapsed);
  /// The pair and wall passes of compute_forces, without the sums to elements and clumps.
  void compute_contact_forces(double elapsed);
  /// The pair pass, its rows' sums left in the clumps' (and, if kept, the
  /// elements') force and torque for the sums to go on from.
  void pair_pass(double dt, bool keep_element_sums);
  /// Marks walls active or removed at time_, releasing the history of a wall just removed.
  void update_wall_activity();
  void set_clump_margins();
  bool list_may_be_stale(const ListStaleness& moved) const;
  /// The wall slots for the elements at position_at_rebuild_ (at a rebuild), history carried over.
  void build_wall_slots();
  /// The end of a step for contact model Model (false, doing nothing, if that is
  /// not this simulation's model): wall contacts, sums to elements and clumps and
  /// the closing half kick in one pass over clumps; the element sums are kept
  /// (written to elements_) only if keep_element_sums.
  template <class Model>
  bool finish_step(double dt, bool keep_element_sums);
  void check_initial_overlaps() const;
  BodyView body_view() const;
  /// The wall pass of this simulation's model over every slot of an active wall.
  void wall_passes(const BodyView& body, double dt);

  SimulationParams params_;
  Executor exec_;
  const ContactModelEntry* model_ = nullptr;
  std::function<void(const std::string&)> warn_;

  std::vector<ClumpTemplate> templates_;
  ClumpStore clumps_;
  ElementStore elements_;
  std::vector<Wall> walls_;
  PeriodicBox box_;

  ContactStore contacts_;
  // The pairs of the last list that carried history, as the next rebuild's
  // merge reads them (keep_pairs_with_history).
  PairHistory previous_history_;
  CellGrid grid_;
  std::vector<Vec3> position_at_rebuild_;
  // How far stored clump centres may drift before wrap_into_box (DriftLimits).
  Vec3 drift_lo_ = Vec3::Constant(-std::numeric_limits<double>::infinity());
  Vec3 drift_hi_ = Vec3::Constant(std::numeric_limits<double>::infinity());
  std::vector<double> clump_margin_;  // m, per clump: its share of the list's cut-off beyond touching
  std::vector<double> reach_radius_;  // m, per element: radius + margin, the search's input

  // Wall contacts of the elements near each wall, rebuilt with the contact
  // list; the spare list is the next build target.
  WallSlotList wall_slots_, spare_wall_slots_;
  std::vector<std::uint8_t> wall_active_;

  StabilityLimit stability_;
  double skin_ = 0.0;
  double neck_reach_ = 0.0;  // m, added to the contact list's cut-off (cohesion_range)
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  std::uint64_t rebuilds_ = 0;
  StepTimings timings_;
  bool initialized_ = false;
};

}  // namespace regolith
