#include "preprocessing/grain_mass.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace regolith::prep {

GrainVoxels extract_grain(const LabelVolume& labels, std::uint32_t label, const std::array<std::uint32_t, 3>& lo,
                          const std::array<std::uint32_t, 3>& hi) {
  const Dims& d = labels.dims;
  if (hi[0] >= d.nx || hi[1] >= d.ny || hi[2] >= d.nz || lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2])
    throw std::invalid_argument("grain " + std::to_string(label) + ": bounding box outside the label volume");
  GrainVoxels g;
  g.label = label;
  g.voxel_size = labels.voxel_size;
  g.dims = {hi[0] - lo[0] + 3u, hi[1] - lo[1] + 3u, hi[2] - lo[2] + 3u};
  g.origin = {long(lo[0]) - 1, long(lo[1]) - 1, long(lo[2]) - 1};
  g.mask.assign(g.dims.count(), 0);
  for (std::size_t z = lo[2]; z <= hi[2]; ++z)
    for (std::size_t y = lo[1]; y <= hi[1]; ++y)
      for (std::size_t x = lo[0]; x <= hi[0]; ++x)
        if (labels.at(x, y, z) == label) {
          g.mask[g.dims.index(x - lo[0] + 1, y - lo[1] + 1, z - lo[2] + 1)] = 1;
          ++g.voxels;
        }
  return g;
}

std::vector<VoxelBox> label_boxes(const LabelVolume& labels) {
  std::vector<VoxelBox> boxes;
  const Dims& d = labels.dims;
  for (std::size_t z = 0, i = 0; z < d.nz; ++z)
    for (std::size_t y = 0; y < d.ny; ++y)
      for (std::size_t x = 0; x < d.nx; ++x, ++i) {
        const std::uint32_t l = labels.data[i];
        if (l >= boxes.size()) boxes.resize(std::size_t(l) + 1);
        VoxelBox& b = boxes[l];
        const std::array<std::uint32_t, 3> p{std::uint32_t(x), std::uint32_t(y), std::uint32_t(z)};
        if (b.voxels++ == 0) {
          b.lo = b.hi = p;
        } else {
          for (int a = 0; a < 3; ++a) b.lo[a] = std::min(b.lo[a], p[a]), b.hi[a] = std::max(b.hi[a], p[a]);
        }
      }
  return boxes;
}

GrainVoxels grain_from_mask(const MaskVolume& mask, std::uint32_t label) {
  GrainVoxels g;
  g.label = label;
  g.voxel_size = mask.voxel_size;
  g.dims = {mask.dims.nx + 2, mask.dims.ny + 2, mask.dims.nz + 2};
  g.origin = {-1, -1, -1};
  g.mask.assign(g.dims.count(), 0);
  for (std::size_t z = 0; z < mask.dims.nz; ++z)
    for (std::size_t y = 0; y < mask.dims.ny; ++y)
      for (std::size_t x = 0; x < mask.dims.nx; ++x)
        if (mask.at(x, y, z)) {
          g.mask[g.dims.index(x + 1, y + 1, z + 1)] = 1;
          ++g.voxels;
        }
  return g;
}

MassProperties mass_properties(const GrainVoxels& g, double density) {
  if (!(density > 0.0)) throw std::invalid_argument("mass properties: density must be > 0");
  if (!(g.voxel_size > 0.0)) throw std::invalid_argument("mass properties: voxel size unknown");
  if (g.voxels == 0) throw std::invalid_argument("mass properties: grain " + std::to_string(g.label) + " is empty");
  // First and second moments of the voxel centres in local voxel units (exact in
  // double for any realistic grain), then scaled to metres.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  for (std::size_t z = 0; z < g.dims.nz; ++z)
    for (std::size_t y = 0; y < g.dims.ny; ++y)
      for (std::size_t x = 0; x < g.dims.nx; ++x)
        if (g.mask[g.dims.index(x, y, z)]) {
          const Eigen::Vector3d p{double(x), double(y), double(z)};
          sum += p;
          outer += p * p.transpose();
        }
  const double n = double(g.voxels), h = g.voxel_size;
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Matrix3d cov = outer / n - mean * mean.transpose();  // voxel^2, per voxel
  MassProperties m;
  m.volume = n * h * h * h;
  m.mass = density * m.volume;
  const Eigen::Vector3d origin(double(g.origin[0]), double(g.origin[1]), double(g.origin[2]));
  m.centre_of_mass = voxel_to_metres(origin + mean, h);
  // Point masses: m (tr(C) I - C); each cube adds m h^2 / 6 about every axis.
  m.inertia = m.mass * h * h * (cov.trace() * Eigen::Matrix3d::Identity() - cov + Eigen::Matrix3d::Identity() / 6.0);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m.inertia);
  m.principal_moments = eig.eigenvalues();
  m.principal_axes = eig.eigenvectors();
  if (m.principal_axes.determinant() < 0.0) m.principal_axes.col(2) = -m.principal_axes.col(2);
  return m;
}

Eigen::Vector3d to_body_frame(const MassProperties& m, const Eigen::Vector3d& position_m) {
  return m.principal_axes.transpose() * (position_m - m.centre_of_mass);
}

}  // namespace regolith::prep
