// Small helpers shared by the physics tests: sphere masses from first
// principles, simulations whose warnings are collected instead of printed, and
// look-ups of contacts by element pair.
#pragma once

#include "engine/simulation.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace regolith::test {

inline constexpr double kDensity = 2700.0;  // kg/m^3, Table 3 (2.7 g/cm^3)

inline double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }
inline double sphere_mass(double r, double density = kDensity) { return density * sphere_volume(r); }

/// Table 3 of the paper in SI units (kn 1e4 g/s^2 = 10 N/m, ...).
inline ContactParams table3_contact() {
  ContactParams c;
  c.kn = 10.0;
  c.kt = 2.5;
  c.cn = 1.0e-5;
  c.ct = 0.5e-5;
  c.friction = std::tan(27.0 * std::numbers::pi / 180.0);
  return c;
}

/// A number uniform in [lo, hi) from one draw of gen.
inline double uniform(std::mt19937& gen, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(gen()) / 4294967296.0);
}

/// An unbounded wall through `point` facing `normal`, removed at `remove_at` s.
inline Wall plane_wall(const char* name, const Vec3& point, const Vec3& normal,
                       double remove_at = std::numeric_limits<double>::infinity()) {
  Wall w;
  w.name = name;
  w.point = point;
  w.normal = normal;
  w.remove_at = remove_at;
  return w;
}

/// Four unequal spheres (radii r, 0.8 r, 0.7 r, 0.6 r) on three axes: a clump
/// with unequal principal moments, for the tests' beds of many clumps.
inline ClumpTemplate four_sphere_clump(double r) {
  const std::array<Vec3, 4> c{Vec3(0.0, 0.0, 0.0), Vec3(1.6 * r, 0.0, 0.0), Vec3(0.0, 1.5 * r, 0.0),
                              Vec3(0.0, 0.0, 1.4 * r)};
  const std::array<double, 4> rad{r, 0.8 * r, 0.7 * r, 0.6 * r};
  return ClumpTemplate::from_spheres(c, rad, kDensity);
}

/// Parameters with zero gravity, one thread and the given contact law.
inline SimulationParams quiet_params(double dt, const ContactParams& contact) {
  SimulationParams p;
  p.time_step = dt;
  p.gravity = Vec3::Zero();
  p.contact = contact;
  p.threads = 1;
  return p;
}

/// A Simulation that stores its warnings in `warnings` instead of printing them.
struct QuietSimulation {
  std::vector<std::string> warnings;
  Simulation sim;
  explicit QuietSimulation(const SimulationParams& p) : sim(p) {
    sim.set_warning_handler([this](const std::string& m) { warnings.push_back(m); });
  }
  QuietSimulation(const QuietSimulation&) = delete;
  QuietSimulation& operator=(const QuietSimulation&) = delete;
};

inline ClumpInit at(const Vec3& x, const Vec3& v = Vec3::Zero(), const Vec3& w = Vec3::Zero()) {
  ClumpInit c;
  c.position = x;
  c.velocity = v;
  c.angular_velocity = w;
  return c;
}

/// Indices in the contact list of every candidate contact between elements a and b.
inline std::vector<std::size_t> contacts_between(const Simulation& sim, ElementId a, ElementId b) {
  const ElementId lo = std::min(a, b);
  const ElementId hi = std::max(a, b);
  const ContactStore& cs = sim.contacts();
  std::vector<std::size_t> out;
  for (std::size_t p = 0; p < cs.size(); ++p)
    if (cs.first[p] == lo && cs.second[p] == hi) out.push_back(p);
  return out;
}

/// Sum of the forces on element `lo` (the pair's first element) from all contacts with `hi`.
inline Vec3 pair_force_on_first(const Simulation& sim, ElementId lo, ElementId hi) {
  Vec3 f = Vec3::Zero();
  for (std::size_t p : contacts_between(sim, lo, hi)) f += sim.contacts().force_on_first[p];
  return f;
}

/// A double's bit pattern, for tests that compare results bit for bit.
inline std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }
inline bool same_bits(const Vec3& a, const Vec3& b) {
  return bits(a.x()) == bits(b.x()) && bits(a.y()) == bits(b.y()) && bits(a.z()) == bits(b.z());
}

inline double relative_error(double measured, double expected) {
  return std::abs(measured - expected) / std::abs(expected);
}

}  // namespace regolith::test
