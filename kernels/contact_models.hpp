// The one table of contact models, chosen by name (`contact.model`). Adding a
// model is a header with the model struct and one row here; no core file changes.
#pragma once

#include "kernels/contact_law.hpp"
#include "kernels/pair_force_pass.hpp"
#include "kernels/wall_force_pass.hpp"

#include <array>
#include <string_view>

namespace regolith {

/// Material parameters shared by all models; each model reads what it uses.
using ContactParams = LinearSpringDashpot::Params;

struct ContactModelEntry {
  std::string_view name;
  void (*pair_pass)(const Executor&, const BodyView&, const ContactParams&, double, ContactStore&);
  void (*wall_pass)(const Executor&, const BodyView&, const Wall&, const ContactParams&, double, WallSlots);
};

inline constexpr std::array contact_models{
    ContactModelEntry{LinearSpringDashpot::name, &pair_force_pass<LinearSpringDashpot>,
                      &wall_force_pass<LinearSpringDashpot>},
};

/// nullptr when no model has that name.
inline const ContactModelEntry* find_contact_model(std::string_view name) {
  for (const auto& m : contact_models)
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace regolith
