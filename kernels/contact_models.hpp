// The one table of contact models, chosen by name (`contact.model`). Adding a
// model is a header with the model struct and one row here; no core file changes.
// The paper's linear law comes alone ("linear") or with the optional terms:
// rolling resistance, cohesion, or both. A term that is compiled out costs nothing
// in the hot loop; kernels/contact_law.hpp says what each parameter means.
#pragma once

#include "kernels/cohesion.hpp"
#include "kernels/contact_law.hpp"
#include "kernels/pair_force_pass.hpp"
#include "kernels/rolling_resistance.hpp"
#include "kernels/wall_force_pass.hpp"

#include <array>
#include <string_view>

namespace regolith {

/// The linear law plus the optional terms selected at compile time.
template <bool kRolling, bool kCohesion>
struct LinearWithTerms {
  using Params = ContactParams;
  static constexpr const char* name = kRolling && kCohesion ? "linear_rolling_cohesion"
                                      : kRolling            ? "linear_rolling"
                                                            : "linear_cohesion";
  /// Pairs apart may still pull (the cohesive neck), up to apart_reach(); see apart().
  static constexpr bool acts_apart = kCohesion;
  static constexpr bool keeps_rolling_torque = kRolling;

  ContactForce operator()(const ContactGeometry& g, const PairKinematics& k, const Params& p, double dt,
                          ContactHistory& h) const {
    const double attraction = kCohesion ? cohesive_pull_off(g, p) : 0.0;
    double repulsion = 0.0;
    ContactForce f{linear_spring_dashpot_force(g, k, p, dt, h, attraction, repulsion), Vec3::Zero()};
    if constexpr (kRolling) f.couple_on_i = rolling_resistance_couple(g, k, p, dt, h, repulsion);
    return f;
  }

  /// The largest gap at which apart() can pull (0: none).
  double apart_reach(const ContactGeometry& g, const Params& p) const { return cohesive_neck_reach(g, p); }

  /// Surfaces `gap` > 0 apart (g.overlap unused): the neck's pull on i, towards j.
  Vec3 apart(double gap, const ContactGeometry& g, const PairKinematics& k, const Params& p) const {
    return cohesive_neck_pull(gap, k.relative_velocity.dot(g.normal), g, p) * g.normal;
  }
};

struct ContactModelEntry {
  std::string_view name;
  bool uses_rolling_friction;
  bool uses_cohesion;
  bool keeps_rolling_torque;
  void (*pair_pass)(const Executor&, const BodyView&, const ContactParams&, double, ContactStore&, const RowSums&);
  void (*wall_pass)(const Executor&, const BodyView&, std::span<const Wall>, std::span<const std::uint8_t>,
                    const ContactParams&, double, const WallSlots&);
};

template <class Model>
constexpr ContactModelEntry contact_model_entry(bool rolling, bool cohesion) {
  return {
      Model::name, rolling, cohesion, Model::keeps_rolling_torque, &pair_force_pass<Model>, &wall_force_pass<Model>};
}

inline constexpr std::array contact_models{
    contact_model_entry<LinearSpringDashpot>(false, false),
    contact_model_entry<LinearWithTerms<true, false>>(true, false),
    contact_model_entry<LinearWithTerms<false, true>>(false, true),
    contact_model_entry<LinearWithTerms<true, true>>(true, true),
};

/// nullptr when no model has that name.
inline const ContactModelEntry* find_contact_model(std::string_view name) {
  for (const auto& m : contact_models)
    if (m.name == name) return &m;
  return nullptr;
}

/// The model that has exactly the terms whose parameters are non-zero.
inline const ContactModelEntry& contact_model_for(const ContactParams& p) {
  for (const auto& m : contact_models)
    if (m.uses_rolling_friction == (p.rolling_friction > 0.0) && m.uses_cohesion == (p.cohesion > 0.0)) return m;
  return contact_models[0];
}

}  // namespace regolith
