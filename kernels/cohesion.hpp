// Cohesion: a constant attractive normal force while two surfaces touch, the
// Derjaguin-Muller-Toporov pull-off 2 pi w R* for a work of adhesion w (J/m^2).
// It is the simplest model with a pull-off strength: a contact breaks when it is
// pulled harder than that. It adds no range beyond contact, so contact detection
// is unchanged; the price is that a grain arriving with speed can still bounce
// off (there is no JKR neck to stretch). tests/test_contact_terms.cpp checks the
// equilibrium overlap 2 pi w R* / kn and the pull-off threshold. For scale: two 80 um grains of density 2700 kg/m^3
// weigh 7e-9 N at g = 9.81 m/s^2, so w = 6e-5 J/m^2 gives a Bond number (pull-off over weight) of 1; at lunar gravity
// (1.62 m/s^2) the same w gives 6.
#pragma once

#include "kernels/contact_law.hpp"

#include <numbers>

namespace regolith {

inline double cohesive_pull_off(const ContactGeometry& g, const ContactParams& p) {
  return 2.0 * std::numbers::pi * p.cohesion * g.effective_radius;
}

}  // namespace regolith
