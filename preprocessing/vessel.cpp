#include "preprocessing/vessel.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace regolith::prep {
namespace {

// Radius bin (integer part of the distance from the axis) of every (x, y)
// column, computed once per axis rather than once per voxel.
std::vector<double> column_radius(const Dims& d, double cx, double cy) {
  std::vector<double> r(d.nx * d.ny);
  for (std::size_t y = 0; y < d.ny; ++y)
    for (std::size_t x = 0; x < d.nx; ++x)
      r[y * d.nx + x] = std::hypot(static_cast<double>(x) - cx, static_cast<double>(y) - cy);
  return r;
}

std::vector<std::size_t> radius_bins(const Dims& d, double cx, double cy) {
  const std::vector<double> r = column_radius(d, cx, cy);
  return std::vector<std::size_t>(r.begin(), r.end());
}

struct Profile {
  std::vector<double> sum, sum_sq, n;
  double mean(std::size_t b) const { return n[b] > 0 ? sum[b] / n[b] : 0.0; }
  double sd(std::size_t b) const {
    if (n[b] < 2) return 0.0;
    const double m = mean(b);
    return std::sqrt(std::max(0.0, sum_sq[b] / n[b] - m * m));
  }
};

Profile radial_profile(const GrayVolume& g, double cx, double cy, std::size_t bins) {
  Profile p{std::vector<double>(bins, 0.0), std::vector<double>(bins, 0.0), std::vector<double>(bins, 0.0)};
  const Dims d = g.dims;
  const std::vector<std::size_t> bin = radius_bins(d, cx, cy);
  for (std::size_t z = 0; z < d.nz; ++z)
    for (std::size_t xy = 0; xy < d.nx * d.ny; ++xy) {
      const std::size_t b = bin[xy];
      if (b >= bins) continue;
      const double v = g.data[z * d.nx * d.ny + xy];
      p.sum[b] += v, p.sum_sq[b] += v * v, p.n[b] += 1.0;
    }
  return p;
}

}  // namespace

VesselFit find_vessel(const GrayVolume& g, const ValleyThreshold& levels) {
  // The wall is a band of radii whose gray level is homogeneous (low spread
  // over angle and z, like the void outside) but not the void's; the grain
  // pack inside has a wide spread (void and solid mixed).
  const Dims d = g.dims;
  const double contrast = levels.solid_peak - levels.void_peak;
  VesselFit fit;
  if (!(contrast > 0)) return fit;
  // First guess of the axis: the centroid of everything that is not void (the
  // wall and the grains it holds), good to a voxel or two.
  double cx = 0.5 * static_cast<double>(d.nx - 1), cy = 0.5 * static_cast<double>(d.ny - 1);
  {
    double sx = 0, sy = 0, n = 0;
    for (std::size_t z = 0; z < d.nz; ++z)
      for (std::size_t y = 0; y < d.ny; ++y)
        for (std::size_t x = 0; x < d.nx; ++x)
          if (std::abs(g.data[d.index(x, y, z)] - levels.void_peak) > 0.5 * contrast)
            sx += static_cast<double>(x), sy += static_cast<double>(y), n += 1;
    if (n > 0) cx = sx / n, cy = sy / n;
  }
  const auto bins = static_cast<std::size_t>(std::min(d.nx, d.ny) / 2);
  for (int pass = 0; pass < 3; ++pass) {
    const Profile p = radial_profile(g, cx, cy, bins);
    auto is_wall = [&](std::size_t b) {
      return p.n[b] > 0 && std::abs(p.mean(b) - levels.void_peak) > 0.25 * contrast && p.sd(b) < 0.2 * contrast;
    };
    std::size_t outer = bins;
    for (std::size_t b = bins; b-- > 1;)
      if (is_wall(b)) {
        outer = b;
        break;
      }
    if (outer == bins) return VesselFit{};
    std::size_t inner = outer;
    while (inner > 1 && is_wall(inner - 1)) --inner;
    if (static_cast<double>(outer - inner + 1) > 0.25 * static_cast<double>(outer)) return VesselFit{};
    // The wall's blurred inner face: step inwards while the level is still
    // closer to the wall's than to a mixture's spread.
    fit = {true, cx, cy, static_cast<double>(inner), static_cast<double>(outer + 1), p.mean(inner)};
    // Re-centre on the wall voxels (a full ring averages to its axis).
    double sx = 0, sy = 0, n = 0;
    const double tolerance = 2.0 * std::max(1.0, p.sd(inner));
    const std::vector<double> radius = column_radius(d, cx, cy);
    for (std::size_t z = 0; z < d.nz; ++z)
      for (std::size_t xy = 0; xy < d.nx * d.ny; ++xy) {
        if (radius[xy] < fit.inner_radius - 2.0 || radius[xy] > fit.outer_radius + 2.0) continue;
        if (std::abs(g.data[z * d.nx * d.ny + xy] - fit.wall_level) > tolerance) continue;
        sx += static_cast<double>(xy % d.nx), sy += static_cast<double>(xy / d.nx), n += 1;
      }
    if (n == 0) break;
    cx = sx / n;
    cy = sy / n;
  }
  return fit;
}

MaskVolume region_inside(const Dims& dims, double voxel_size, const VesselFit& v, double margin) {
  MaskVolume roi(dims, voxel_size, 1);
  if (!v.found) return roi;
  const double limit = v.inner_radius - margin;
  const std::vector<double> radius = column_radius(dims, v.cx, v.cy);
  for (std::size_t z = 0; z < dims.nz; ++z)
    for (std::size_t xy = 0; xy < dims.nx * dims.ny; ++xy) roi.data[z * dims.nx * dims.ny + xy] = radius[xy] < limit;
  return roi;
}

double correct_cupping(GrayVolume& g, const MaskVolume& roi, const VesselFit& v, int threshold) {
  const Dims d = g.dims;
  const double cx = v.found ? v.cx : 0.5 * static_cast<double>(d.nx - 1);
  const double cy = v.found ? v.cy : 0.5 * static_cast<double>(d.ny - 1);
  const std::vector<std::size_t> bin = radius_bins(d, cx, cy);
  // As many bins as the farthest column needs (the axis may be off-centre).
  const std::size_t bins = *std::max_element(bin.begin(), bin.end()) + 1;
  std::vector<double> solid_sum(bins, 0), solid_n(bins, 0), void_sum(bins, 0), void_n(bins, 0);
  auto radius_bin = [&](std::size_t x, std::size_t y) { return bin[y * d.nx + x]; };
  for (std::size_t z = 0; z < d.nz; ++z)
    for (std::size_t y = 0; y < d.ny; ++y)
      for (std::size_t x = 0; x < d.nx; ++x) {
        const std::size_t at = d.index(x, y, z);
        if (!roi.data[at]) continue;
        const std::size_t b = radius_bin(x, y);
        if (g.data[at] > threshold)
          solid_sum[b] += g.data[at], solid_n[b] += 1;
        else
          void_sum[b] += g.data[at], void_n[b] += 1;
      }
  double s_all = 0, s_n = 0, v_all = 0, v_n = 0;
  for (std::size_t b = 0; b < bins; ++b)
    s_all += solid_sum[b], s_n += solid_n[b], v_all += void_sum[b], v_n += void_n[b];
  if (s_n == 0 || v_n == 0) return 0.0;
  const double solid_ref = s_all / s_n, void_ref = v_all / v_n;
  // Per-radius levels, pooled over the narrowest window holding enough voxels
  // of each phase for a level good to about one gray level (the innermost
  // radii have few voxels); narrow, so that the drift is followed closely.
  std::vector<double> solid_level(bins, solid_ref), void_level(bins, void_ref);
  for (std::size_t b = 0; b < bins; ++b) {
    double ss = solid_sum[b], sn = solid_n[b], vs = void_sum[b], vn = void_n[b];
    for (std::size_t w = 1; (sn < 64 || vn < 64) && w < bins; ++w) {
      if (b >= w) ss += solid_sum[b - w], sn += solid_n[b - w], vs += void_sum[b - w], vn += void_n[b - w];
      if (b + w < bins) ss += solid_sum[b + w], sn += solid_n[b + w], vs += void_sum[b + w], vn += void_n[b + w];
    }
    if (sn > 0) solid_level[b] = ss / sn;
    if (vn > 0) void_level[b] = vs / vn;
  }
  double largest = 0.0;
  const double top = g.bits <= 8 ? 255.0 : 65535.0;
  for (std::size_t z = 0; z < d.nz; ++z)
    for (std::size_t y = 0; y < d.ny; ++y)
      for (std::size_t x = 0; x < d.nx; ++x) {
        const std::size_t at = d.index(x, y, z);
        if (!roi.data[at]) continue;
        const std::size_t b = radius_bin(x, y);
        const double span = solid_level[b] - void_level[b];
        if (span <= 0) continue;
        const double value = void_ref + (g.data[at] - void_level[b]) * (solid_ref - void_ref) / span;
        const double clamped = std::clamp(std::round(value), 0.0, top);
        largest = std::max(largest, std::abs(clamped - g.data[at]));
        g.data[at] = static_cast<std::uint16_t>(clamped);
      }
  return largest;
}

}  // namespace regolith::prep
