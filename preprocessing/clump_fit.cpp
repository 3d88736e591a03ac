#include "preprocessing/clump_fit.hpp"

#include "preprocessing/distance_transform.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>

namespace regolith::prep {
namespace {

constexpr int kNeighbours[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};

// Squared Euclidean distance (voxels^2) from each grain voxel to the nearest non-grain voxel.
Volume<std::uint32_t> grain_edt(const GrainVoxels& g) {
  MaskVolume m(g.dims, g.voxel_size, 0);
  m.data = g.mask;
  return squared_distance_transform(m, Executor(1));
}

Eigen::Vector3d global_centre(const GrainVoxels& g, std::size_t x, std::size_t y, std::size_t z) {
  return {double(long(x) + g.origin[0]), double(long(y) + g.origin[1]), double(long(z) + g.origin[2])};
}

bool centre_inside(const GrainVoxels& g, const Eigen::Vector3d& c) {
  return g.contains(std::lround(c.x()), std::lround(c.y()), std::lround(c.z()));
}

// k-means of the voxel centres with farthest-point seeds (the first at the
// deepest voxel); each centre is snapped to the nearest voxel of its cluster so
// that it lies in the grain, and its radius is the depth there.
std::vector<Sphere> kmeans_spheres(const GrainVoxels& g, const Volume<std::uint32_t>& edt, int spheres) {
  std::vector<Eigen::Vector3d> voxels;
  std::vector<double> depth;
  for (std::size_t z = 0; z < g.dims.nz; ++z)
    for (std::size_t y = 0; y < g.dims.ny; ++y)
      for (std::size_t x = 0; x < g.dims.nx; ++x)
        if (g.mask[g.dims.index(x, y, z)]) {
          voxels.push_back(global_centre(g, x, y, z));
          depth.push_back(std::sqrt(double(edt.at(x, y, z))) - 0.5);
        }
  const std::size_t n = voxels.size(), k = std::min<std::size_t>(std::size_t(std::max(spheres, 1)), n);
  std::vector<std::size_t> seed{std::size_t(std::max_element(depth.begin(), depth.end()) - depth.begin())};
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  while (seed.size() < k) {
    const Eigen::Vector3d& last = voxels[seed.back()];
    for (std::size_t i = 0; i < n; ++i) nearest[i] = std::min(nearest[i], (voxels[i] - last).squaredNorm());
    seed.push_back(std::size_t(std::max_element(nearest.begin(), nearest.end()) - nearest.begin()));
  }
  std::vector<Eigen::Vector3d> centre(k);
  for (std::size_t c = 0; c < k; ++c) centre[c] = voxels[seed[c]];
  std::vector<std::size_t> owner(n, 0);
  for (int iteration = 0; iteration < 10; ++iteration) {
    std::vector<Eigen::Vector3d> sum(k, Eigen::Vector3d::Zero());
    std::vector<std::size_t> count(k, 0);
    for (std::size_t i = 0; i < n; ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < k; ++c)
        if (const double d = (voxels[i] - centre[c]).squaredNorm(); d < best) best = d, owner[i] = c;
      sum[owner[i]] += voxels[i];
      ++count[owner[i]];
    }
    for (std::size_t c = 0; c < k; ++c)
      if (count[c]) centre[c] = sum[c] / double(count[c]);
  }
  std::vector<Sphere> out(k);
  std::vector<double> snap(k, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i)
    if (const double d = (voxels[i] - centre[owner[i]]).squaredNorm(); d < snap[owner[i]]) {
      snap[owner[i]] = d;
      out[owner[i]] = {voxels[i], std::max(0.5, depth[i])};
    }
  for (std::size_t c = 0; c < k; ++c)  // an emptied cluster keeps its seed
    if (!std::isfinite(snap[c])) out[c] = {voxels[seed[c]], std::max(0.5, depth[seed[c]])};
  return out;
}

}  // namespace

SurfacePoints surface_points(const GrainVoxels& g) {
  SurfacePoints s;
  for (std::size_t z = 0; z < g.dims.nz; ++z)
    for (std::size_t y = 0; y < g.dims.ny; ++y)
      for (std::size_t x = 0; x < g.dims.nx; ++x) {
        if (!g.mask[g.dims.index(x, y, z)]) continue;
        const Eigen::Vector3d c = global_centre(g, x, y, z);
        for (const auto& nb : kNeighbours) {
          // The margin guarantees the neighbour is inside the box.
          const std::size_t i = g.dims.index(x + nb[0], y + nb[1], z + nb[2]);
          if (g.mask[i]) continue;
          const Eigen::Vector3d n(nb[0], nb[1], nb[2]);
          s.points.push_back(c + 0.5 * n);
          s.normals.push_back(n);
        }
      }
  return s;
}

std::optional<std::string> degenerate_reason(const GrainVoxels& g, std::size_t min_voxels) {
  if (g.voxels < std::max<std::size_t>(min_voxels, 1))
    return "only " + std::to_string(g.voxels) + " voxels (fewer than " + std::to_string(min_voxels) + ")";
  std::array<std::size_t, 3> lo{g.dims.nx, g.dims.ny, g.dims.nz}, hi{0, 0, 0};
  bool interior = false;
  for (std::size_t z = 0; z < g.dims.nz; ++z)
    for (std::size_t y = 0; y < g.dims.ny; ++y)
      for (std::size_t x = 0; x < g.dims.nx; ++x) {
        if (!g.mask[g.dims.index(x, y, z)]) continue;
        const std::array<std::size_t, 3> p{x, y, z};
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
        bool all = true;
        for (const auto& nb : kNeighbours) all = all && g.mask[g.dims.index(x + nb[0], y + nb[1], z + nb[2])];
        interior = interior || all;
      }
  for (int a = 0; a < 3; ++a)
    if (hi[a] == lo[a]) return std::string("one voxel thick along ") + "xyz"[a] + " (a flat sheet or a line)";
  if (!interior) return "no interior voxel (every voxel is on the surface: a sheet or a line)";
  return std::nullopt;
}

ClumpFit fit_attraction(const GrainVoxels& g, const SurfacePoints& surface, const ClumpFitSettings& s) {
  const auto edt = grain_edt(g);
  std::vector<Sphere> sph = kmeans_spheres(g, edt, s.spheres);
  const auto& pts = surface.points;
  const std::size_t n = pts.size(), k = sph.size();
  const double req = equivalent_radius(g.voxels);
  std::vector<double> dist(n * k);
  std::vector<double> cap(k);
  std::vector<Eigen::Matrix4d> normal(k);
  std::vector<Eigen::Vector4d> gradient(k);
  std::vector<std::size_t> count(k);
  ClumpFit best;
  best.surface_error = std::numeric_limits<double>::infinity();
  int since_best = 0, relocations = 0;
  double last_change = std::numeric_limits<double>::infinity();
  best.converged = false;
  for (int it = 0; it <= s.max_iterations; ++it) {
    std::fill(cap.begin(), cap.end(), std::numeric_limits<double>::infinity());
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t c = 0; c < k; ++c) {
        const double d = (pts[j] - sph[c].centre).norm();
        dist[j * k + c] = d;
        cap[c] = std::min(cap[c], d);
      }
    for (std::size_t c = 0; c < k; ++c) sph[c].radius = std::clamp(sph[c].radius, 0.25, cap[c] + s.max_protrusion);
    // Each surface point pulls on the sphere whose surface is nearest to it.
    std::fill(normal.begin(), normal.end(), Eigen::Matrix4d::Zero());
    std::fill(gradient.begin(), gradient.end(), Eigen::Vector4d::Zero());
    std::fill(count.begin(), count.end(), 0);
    double sum = 0.0, worst = -1.0;
    std::size_t worst_point = 0;
    for (std::size_t j = 0; j < n; ++j) {
      std::size_t owner = 0;
      double gap = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < k; ++c)
        if (const double e = std::abs(dist[j * k + c] - sph[c].radius); e < gap) gap = e, owner = c;
      sum += gap;
      if (gap > worst) worst = gap, worst_point = j;
      const double d = dist[j * k + owner];
      if (d < 1e-9) continue;
      const Eigen::Vector4d jac((sph[owner].centre - pts[j]).x() / d, (sph[owner].centre - pts[j]).y() / d,
                                (sph[owner].centre - pts[j]).z() / d, -1.0);
      // Iteratively reweighted: the step minimises sum |d - r| (Es itself), not its square.
      const double w = 1.0 / std::max(gap, 0.2);
      normal[owner] += w * jac * jac.transpose();
      gradient[owner] += w * jac * (d - sph[owner].radius);
      ++count[owner];
    }
    const double es = sum / (double(n) * req);
    if (es < best.surface_error * (1.0 - 1e-6)) {
      best.spheres = sph;
      best.surface_error = es;
      since_best = 0;
    } else if (++since_best >= s.patience) {
      best.converged = true;
    }
    best.iterations = it;
    if (last_change < s.tolerance) best.converged = true;
    if (best.converged || it == s.max_iterations) break;
    // Pseudo-time step: damped Gauss-Newton of the residuals, at most a voxel.
    last_change = 0.0;
    for (std::size_t c = 0; c < k; ++c) {
      if (count[c] == 0) {
        if (relocations >= 2 * int(k)) continue;
        ++relocations;
        sph[c] = {pts[worst_point] - 0.5 * surface.normals[worst_point], 0.5};
        last_change = std::numeric_limits<double>::infinity();
        continue;
      }
      Eigen::Matrix4d a = normal[c];
      a.diagonal() += 0.1 * normal[c].diagonal() + Eigen::Vector4d::Constant(1e-6 * double(count[c]));
      Eigen::Vector4d step = -a.ldlt().solve(gradient[c]);
      if (!step.allFinite()) continue;
      if (const double len = step.norm(); len > 1.0) step /= len;
      Eigen::Vector3d move = step.head<3>();
      while (move.norm() > 1e-6 && !centre_inside(g, sph[c].centre + move)) move *= 0.5;
      if (!centre_inside(g, sph[c].centre + move)) move.setZero();
      sph[c].centre += move;
      sph[c].radius = std::max(0.25, sph[c].radius + step[3]);
      last_change = std::max({last_change, move.norm(), std::abs(step[3])});
    }
  }
  return best;
}

ClumpFit fit_inscribed(const GrainVoxels& g, const SurfacePoints& surface, const ClumpFitSettings& s) {
  const auto edt = grain_edt(g);
  struct Candidate {
    double radius;
    Eigen::Vector3d centre;
  };
  std::vector<Candidate> candidates;
  for (std::size_t z = 0; z < g.dims.nz; ++z)
    for (std::size_t y = 0; y < g.dims.ny; ++y)
      for (std::size_t x = 0; x < g.dims.nx; ++x)
        if (g.mask[g.dims.index(x, y, z)])
          candidates.push_back({std::max(0.5, std::sqrt(double(edt.at(x, y, z))) - 0.5), global_centre(g, x, y, z)});
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.radius > b.radius; });
  ClumpFit fit;
  for (const auto& cand : candidates) {
    if (int(fit.spheres.size()) >= s.spheres) break;
    bool covered = false;
    for (const auto& sp : fit.spheres) covered = covered || (cand.centre - sp.centre).norm() < sp.radius;
    if (!covered) fit.spheres.push_back({cand.centre, cand.radius});
  }
  fit.surface_error = surface_error(surface.points, fit.spheres, equivalent_radius(g.voxels));
  return fit;
}

}  // namespace regolith::prep
