// The explicit time-step limit of the contact law on the clumps in a system:
// for every element of every template, the normal spring-dashpot on the mass it
// moves and the tangential spring-dashpot on its rotational inertia (ct acting on
// a small sphere's moment of inertia can be stiffer than kn on its mass).
#pragma once

#include "engine/clump_template.hpp"
#include "kernels/contact_models.hpp"

#include <span>
#include <string>

namespace regolith {

struct StabilityLimit {
  double time_step = 0.0;  // s, the largest stable step for one contact
  std::string reason;      // which element and which part of the law limits it
};

/// Largest stable step of a central-difference integration of m x'' + c x' + k x = 0.
double oscillator_time_step_limit(double stiffness, double damping, double mass);

StabilityLimit time_step_limit(std::span<const ClumpTemplate> templates, const ContactParams& contact);

}  // namespace regolith
