#include "preprocessing/grain_measure.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace regolith::prep {

const char* zingg_name(ZinggClass c) {
  switch (c) {
    case ZinggClass::equidimensional:
      return "equidimensional";
    case ZinggClass::disc:
      return "disc";
    case ZinggClass::rod:
      return "rod";
    case ZinggClass::blade:
      return "blade";
  }
  return "?";
}

ZinggClass zingg_class(double b_over_a, double c_over_b) {
  const double k = 2.0 / 3.0;
  if (b_over_a > k) return c_over_b > k ? ZinggClass::equidimensional : ZinggClass::disc;
  return c_over_b > k ? ZinggClass::rod : ZinggClass::blade;
}

std::vector<GrainMeasure> measure_grains(const LabelVolume& labels) {
  if (!(labels.voxel_size > 0.0)) throw InputError("measure_grains: the voxel size is unknown");
  const Dims d = labels.dims;
  std::uint32_t top = 0;
  for (std::uint32_t l : labels.data) top = std::max(top, l);

  // Exact integer moments about the voxel origin; faces counted per grain.
  struct Sums {
    std::uint64_t n = 0, faces = 0;
    std::int64_t sx = 0, sy = 0, sz = 0, sxx = 0, syy = 0, szz = 0, sxy = 0, sxz = 0, syz = 0;
    std::array<std::uint32_t, 3> lo{~0u, ~0u, ~0u}, hi{0, 0, 0};
  };
  std::vector<Sums> sums(static_cast<std::size_t>(top) + 1);
  for (std::size_t z = 0; z < d.nz; ++z)
    for (std::size_t y = 0; y < d.ny; ++y)
      for (std::size_t x = 0; x < d.nx; ++x) {
        const std::size_t at = d.index(x, y, z);
        const std::uint32_t l = labels.data[at];
        if (!l) continue;
        Sums& s = sums[l];
        const std::int64_t X = static_cast<std::int64_t>(x), Y = static_cast<std::int64_t>(y),
                           Z = static_cast<std::int64_t>(z);
        ++s.n;
        s.sx += X, s.sy += Y, s.sz += Z;
        s.sxx += X * X, s.syy += Y * Y, s.szz += Z * Z, s.sxy += X * Y, s.sxz += X * Z, s.syz += Y * Z;
        const std::array<std::uint32_t, 3> c{static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y),
                                             static_cast<std::uint32_t>(z)};
        for (int a = 0; a < 3; ++a) s.lo[a] = std::min(s.lo[a], c[a]), s.hi[a] = std::max(s.hi[a], c[a]);
        // Faces towards another label or the background; the field-of-view
        // edge is not a grain surface.
        auto face = [&](bool inside, std::size_t other) { s.faces += inside && labels.data[other] != l; };
        face(x > 0, at - 1), face(x + 1 < d.nx, at + 1);
        face(y > 0, at - d.nx), face(y + 1 < d.ny, at + d.nx);
        face(z > 0, at - d.nx * d.ny), face(z + 1 < d.nz, at + d.nx * d.ny);
      }

  const double h = labels.voxel_size;
  std::vector<GrainMeasure> out;
  for (std::uint32_t l = 1; l <= top; ++l) {
    const Sums& s = sums[l];
    if (!s.n) continue;
    GrainMeasure g;
    g.label = l;
    g.voxels = s.n;
    const double n = static_cast<double>(s.n);
    g.volume = n * h * h * h;
    g.equivalent_diameter = std::cbrt(6.0 * g.volume / std::numbers::pi);
    const Eigen::Vector3d mean(static_cast<double>(s.sx) / n, static_cast<double>(s.sy) / n,
                               static_cast<double>(s.sz) / n);
    g.centroid = (mean + Eigen::Vector3d::Constant(0.5)) * h;
    Eigen::Matrix3d cov;
    cov << static_cast<double>(s.sxx) / n, static_cast<double>(s.sxy) / n, static_cast<double>(s.sxz) / n,
        static_cast<double>(s.sxy) / n, static_cast<double>(s.syy) / n, static_cast<double>(s.syz) / n,
        static_cast<double>(s.sxz) / n, static_cast<double>(s.syz) / n, static_cast<double>(s.szz) / n;
    cov -= mean * mean.transpose();
    cov += Eigen::Matrix3d::Identity() / 12.0;  // each voxel is a unit cube, not a point
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Eigen::Vector3d lambda = eig.eigenvalues().cwiseMax(0.0);  // ascending
    g.semi_axes =
        Eigen::Vector3d(std::sqrt(5.0 * lambda[2]), std::sqrt(5.0 * lambda[1]), std::sqrt(5.0 * lambda[0])) * h;
    g.axes.col(0) = eig.eigenvectors().col(2);
    g.axes.col(1) = eig.eigenvectors().col(1);
    g.axes.col(2) = eig.eigenvectors().col(0);
    g.b_over_a = g.semi_axes[0] > 0 ? g.semi_axes[1] / g.semi_axes[0] : 1.0;
    g.c_over_b = g.semi_axes[1] > 0 ? g.semi_axes[2] / g.semi_axes[1] : 1.0;
    g.zingg = zingg_class(g.b_over_a, g.c_over_b);
    g.surface_area = static_cast<double>(s.faces) * h * h * 2.0 / 3.0;
    const double sphere_area = std::numbers::pi * g.equivalent_diameter * g.equivalent_diameter;
    g.sphericity = g.surface_area > 0 ? std::min(1.0, sphere_area / g.surface_area) : 0.0;
    g.box_lo = s.lo;
    g.box_hi = s.hi;
    g.touches_border = s.lo[0] == 0 || s.lo[1] == 0 || s.lo[2] == 0 || s.hi[0] + 1 == d.nx || s.hi[1] + 1 == d.ny ||
                       s.hi[2] + 1 == d.nz;
    out.push_back(g);
  }
  return out;
}

}  // namespace regolith::prep
