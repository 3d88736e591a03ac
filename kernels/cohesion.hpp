// Cohesion: a constant attractive normal force while two surfaces touch, the
// Derjaguin-Muller-Toporov pull-off 2 pi w R* for a work of adhesion w (J/m^2).
// It is the simplest model with a pull-off strength: a contact breaks when it is
// pulled harder than that. By default it adds no range beyond contact, so contact
// detection is unchanged; the price is that a grain arriving with speed bounces
// off (there is no JKR neck to stretch). contact.cohesion_range gives the pull a
// reach beyond contact on the way out (cohesive_neck_pull), and the contact list
// a cut-off longer by that reach.
// tests/test_contact_terms.cpp checks the equilibrium overlap 2 pi w R* / kn,
// the pull-off threshold and the work the neck takes from a separating pair. For scale: two 80 um grains of density
// 2700 kg/m^3 weigh 7e-9 N at g = 9.81 m/s^2, so w = 6e-5 J/m^2 gives a Bond number (pull-off over weight) of 1; at
// lunar gravity (1.62 m/s^2) the same w gives 6.
#pragma once

#include "kernels/contact_law.hpp"

#include <numbers>

namespace regolith {

inline double cohesive_pull_off(const ContactGeometry& g, const ContactParams& p) {
  return 2.0 * std::numbers::pi * p.cohesion * g.effective_radius;
}

/// The neck beyond contact (contact.cohesion_range = lambda > 0): at a gap s
/// between surfaces that are separating (vn > 0), a pull of 2 pi w R* (1 - s /
/// (lambda R*)), zero at s >= lambda R* and for surfaces that approach. The pull
/// acts on the way out only, like the neck of a JKR contact that stretches
/// before it snaps, so each separation through the range costs the pair the
/// work pi w lambda R*^2 (half the pull-off times the range): a grain arriving
/// with less than that is captured, and the capture depends on w against the
/// grains' kinetic energy, as cohesion in a flow should. Without a range (the
/// default) the pull does the same work on the way in as on the way out and
/// captures nothing (docs/diagnosis.md).
inline double cohesive_neck_reach(const ContactGeometry& g, const ContactParams& p) {
  return p.cohesion_range * g.effective_radius;
}

inline double cohesive_neck_pull(double gap, double vn, const ContactGeometry& g, const ContactParams& p) {
  const double reach = cohesive_neck_reach(g, p);
  if (vn <= 0.0 || gap >= reach) return 0.0;
  return cohesive_pull_off(g, p) * (1.0 - gap / reach);
}

}  // namespace regolith
