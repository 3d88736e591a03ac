// Which axes are periodic and over what interval. Non-periodic axes are open:
// the contact grid then spans the elements' bounding box.
#pragma once

#include "engine/types.hpp"

#include <array>
#include <cmath>

namespace regolith {

struct PeriodicBox {
  std::array<bool, 3> periodic{false, false, false};
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();

  double length(int axis) const { return hi[axis] - lo[axis]; }
  bool any() const { return periodic[0] || periodic[1] || periodic[2]; }
  /// Number of periods to subtract to bring x into [lo, hi) along each periodic axis.
  Image wrap_count(const Vec3& x) const {
    Image w = Image::Zero();
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) w[a] = static_cast<std::int32_t>(std::floor((x[a] - lo[a]) / length(a)));
    return w;
  }
  /// Built from three scalars, not written into a zeroed vector one component
  /// at a time: GCC then spills those writes to the stack and reads them back
  /// as one wide load, which stalls store forwarding in the contact search.
  Vec3 offset(const Image& shift) const {
    const auto along = [&](int a) { return periodic[a] ? shift[a] * length(a) : 0.0; };
    return Vec3(along(0), along(1), along(2));
  }
  /// The length along each periodic axis, 0 along open ones: offset(s) is s times it, axis by axis.
  Vec3 periods() const {
    const auto along = [&](int a) { return periodic[a] ? length(a) : 0.0; };
    return Vec3(along(0), along(1), along(2));
  }
};

}  // namespace regolith
