// Boundaries. A wall is a plane through `point` whose `normal` points into the
// domain, optionally bounded to an axis-aligned rectangle [lo, hi] (a plate:
// floor, side plates, a gate). Unbounded walls are one-sided: an element behind
// the plane is pushed back however deep it went. A plate pushes only elements
// that are within one radius of its face or rim. A wall may disappear at
// `remove_at` (seconds), which is how the collapse test's gate opens.
#pragma once

#include "engine/types.hpp"
#include "kernels/contact_law.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace regolith {

struct Wall {
  std::string name;
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  Vec3 lo = Vec3::Constant(-std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(std::numeric_limits<double>::infinity());
  double remove_at = std::numeric_limits<double>::infinity();

  bool bounded() const { return lo.allFinite() || hi.allFinite(); }
  bool active(double time) const { return time < remove_at; }

  /// Contact of a sphere (centre x, radius r) with this wall. On contact, fills
  /// g with the normal from the sphere centre towards the wall and the overlap.
  bool touch(const Vec3& x, double r, ContactGeometry& g) const {
    const double height = (x - point).dot(normal);
    if (height >= r) return false;
    if (!bounded()) {
      g = {-normal, r - height};
      return true;
    }
    const Vec3 foot = x - height * normal;
    const Vec3 nearest = foot.cwiseMax(lo).cwiseMin(hi);
    if ((nearest - foot).squaredNorm() == 0.0) {
      if (height <= -r) return false;  // well behind the plate: not touching it
      g = {-normal, r - height};
      return true;
    }
    if (height < 0.0) return false;  // behind and beside the plate
    const Vec3 to_rim = nearest - x;
    const double dist = to_rim.norm();
    if (dist >= r || dist == 0.0) return false;
    g = {to_rim / dist, r - dist};
    return true;
  }

  /// False only if a sphere (centre x, radius r) that moves less than `margin`
  /// cannot touch this wall: touching needs the centre within r of the plane's
  /// near side (unbounded) or of the plate's rectangle (bounded).
  bool may_touch(const Vec3& x, double r, double margin) const {
    const double height = (x - point).dot(normal);
    const double reach = r + margin;
    if (!bounded()) return height < reach;
    const Vec3 foot = x - height * normal;
    return (foot.cwiseMax(lo).cwiseMin(hi) - x).squaredNorm() < reach * reach;
  }
};

}  // namespace regolith
