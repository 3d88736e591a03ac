// Seeded random numbers with a sequence fixed by the C++ standard (mt19937_64
// plus our own conversion to doubles), so a seed gives the same specimen on every
// platform and standard library.
#pragma once

#include "engine/types.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace regolith {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniformly distributed orientation (Shoemake's method).
  Quat orientation() {
    const double u1 = uniform(), u2 = uniform(), u3 = uniform();
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    const double t2 = 2.0 * std::numbers::pi * u2, t3 = 2.0 * std::numbers::pi * u3;
    return Quat(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3)).normalized();
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace regolith
