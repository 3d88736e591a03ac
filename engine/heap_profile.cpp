#include "engine/heap_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace regolith {

HeapProfile surface_profile(std::span<const Vec3> position, std::span<const double> radius,
                            std::span<const std::uint8_t> fixed, double bin) {
  HeapProfile p;
  p.bin = bin;
  for (std::size_t e = 0; e < position.size(); ++e) {
    if (position[e].x() < 0.0) continue;
    const auto k = static_cast<std::size_t>(position[e].x() / bin);
    if (k >= p.surface.size()) {
      p.surface.resize(k + 1, 0.0);
      p.base.resize(k + 1, 0.0);
    }
    double& slot = fixed[e] ? p.base[k] : p.surface[k];
    slot = std::max(slot, position[e].z() + radius[e]);
  }
  for (std::size_t k = 0; k < p.surface.size(); ++k) p.surface[k] = std::max(p.surface[k], p.base[k]);
  // Trailing bins with nothing free on them are not part of the heap.
  while (!p.surface.empty() && p.surface.back() <= p.base.back()) {
    p.surface.pop_back();
    p.base.pop_back();
  }
  return p;
}

SlopeMeasure measure_slope(const HeapProfile& p, double d) {
  SlopeMeasure m;
  if (p.surface.empty()) return m;
  const double z_max = *std::max_element(p.surface.begin(), p.surface.end());
  std::size_t top = 0;
  for (std::size_t k = 0; k < p.surface.size(); ++k)
    if (p.surface[k] >= z_max - d) top = k;
  std::size_t toe = p.surface.size() - 1;
  for (std::size_t k = top + 1; k < p.surface.size(); ++k)
    if (p.surface[k] - p.base[k] <= d) {
      toe = k;
      break;
    }
  m.x_top = p.x_centre(top);
  m.z_top = p.surface[top];
  m.x_toe = p.x_centre(toe);
  m.z_toe = p.surface[toe];
  constexpr double kDeg = 180.0 / std::numbers::pi;
  m.angle_rule_deg = toe > top ? std::atan2(m.z_top - m.z_toe, m.x_toe - m.x_top) * kDeg : 0.0;

  double sx = 0, sz = 0, sxx = 0, sxz = 0;
  for (std::size_t k = top; k <= toe; ++k) {
    const double x = p.x_centre(k), z = p.surface[k];
    sx += x;
    sz += z;
    sxx += x * x;
    sxz += x * z;
    ++m.fit_points;
  }
  const double n = static_cast<double>(m.fit_points);
  const double denom = n * sxx - sx * sx;
  if (m.fit_points >= 3 && denom > 0.0) {
    m.fit_slope = (n * sxz - sx * sz) / denom;
    m.fit_intercept = (sz - m.fit_slope * sx) / n;
    m.angle_fit_deg = -std::atan(m.fit_slope) * kDeg;
  } else {
    m.angle_fit_deg = m.angle_rule_deg;
  }
  return m;
}

double mean_surface_height(const HeapProfile& p, double width) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < p.surface.size() && p.x_centre(k) < width; ++k) {
    sum += p.surface[k];
    ++n;
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace regolith
