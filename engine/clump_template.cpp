#include "engine/clump_template.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace regolith {
namespace {

void check_spheres(std::span<const Vec3> centres, std::span<const double> radii) {
  if (centres.empty()) throw std::invalid_argument("clump template: no spheres");
  if (centres.size() != radii.size())
    throw std::invalid_argument("clump template: " + std::to_string(centres.size()) + " centres but " +
                                std::to_string(radii.size()) + " radii");
  for (std::size_t k = 0; k < radii.size(); ++k) {
    if (!(radii[k] > 0.0) || !std::isfinite(radii[k]))
      throw std::invalid_argument("clump template: sphere " + std::to_string(k) + " has radius " +
                                  std::to_string(radii[k]) + " (must be > 0)");
    if (!centres[k].allFinite())
      throw std::invalid_argument("clump template: sphere " + std::to_string(k) + " has a non-finite centre");
  }
}

bool any_overlap(std::span<const Vec3> centres, std::span<const double> radii) {
  for (std::size_t a = 0; a < centres.size(); ++a)
    for (std::size_t b = a + 1; b < centres.size(); ++b)
      if ((centres[a] - centres[b]).norm() < radii[a] + radii[b]) return true;
  return false;
}

Mat3 point_inertia(const Vec3& r, double m) { return m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose()); }

}  // namespace

double ClumpTemplate::bounding_radius() const {
  double b = 0.0;
  for (std::size_t k = 0; k < size(); ++k) b = std::max(b, offsets[k].norm() + radii[k]);
  return b;
}

ClumpTemplate ClumpTemplate::from_mass_properties(std::span<const Vec3> centres, std::span<const double> radii,
                                                  double mass, const Vec3& com, const Mat3& inertia_about_com) {
  check_spheres(centres, radii);
  if (!(mass > 0.0)) throw std::invalid_argument("clump template: mass must be > 0");
  Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (inertia_about_com + inertia_about_com.transpose()));
  if (eig.info() != Eigen::Success || !(eig.eigenvalues().minCoeff() > 0.0))
    throw std::invalid_argument("clump template: inertia tensor is not positive definite");
  Mat3 axes = eig.eigenvectors();  // columns: principal axes in the input frame
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  ClumpTemplate t;
  t.mass = mass;
  t.inertia = eig.eigenvalues();
  t.centre_of_mass_input = com;
  t.input_to_body = Quat(Mat3(axes.transpose())).normalized();
  for (std::size_t k = 0; k < centres.size(); ++k) {
    t.offsets.push_back(axes.transpose() * (centres[k] - com));
    t.radii.push_back(radii[k]);
  }
  return t;
}

ClumpTemplate ClumpTemplate::from_spheres(std::span<const Vec3> centres, std::span<const double> radii, double density,
                                          int cells_per_radius) {
  check_spheres(centres, radii);
  if (!(density > 0.0)) throw std::invalid_argument("clump template: density must be > 0");
  double mass = 0.0;
  Vec3 moment = Vec3::Zero();
  Mat3 second = Mat3::Zero();  // inertia about the input origin
  if (!any_overlap(centres, radii)) {
    for (std::size_t k = 0; k < centres.size(); ++k) {
      const double m = density * 4.0 / 3.0 * std::numbers::pi * std::pow(radii[k], 3);
      mass += m;
      moment += m * centres[k];
      second += 0.4 * m * radii[k] * radii[k] * Mat3::Identity() + point_inertia(centres[k], m);
    }
  } else {
    // Midpoint rule over cells of the union's bounding box.
    Vec3 lo = centres[0] - Vec3::Constant(radii[0]);
    Vec3 hi = centres[0] + Vec3::Constant(radii[0]);
    double r_min = radii[0];
    for (std::size_t k = 0; k < centres.size(); ++k) {
      lo = lo.cwiseMin(centres[k] - Vec3::Constant(radii[k]));
      hi = hi.cwiseMax(centres[k] + Vec3::Constant(radii[k]));
      r_min = std::min(r_min, radii[k]);
    }
    const double h = r_min / cells_per_radius;
    const Eigen::Vector3i cells = ((hi - lo) / h).array().ceil().cast<int>();
    const double dm = density * h * h * h;
    for (int z = 0; z < cells.z(); ++z)
      for (int y = 0; y < cells.y(); ++y)
        for (int x = 0; x < cells.x(); ++x) {
          const Vec3 p = lo + h * Vec3(x + 0.5, y + 0.5, z + 0.5);
          bool inside = false;
          for (std::size_t k = 0; k < centres.size() && !inside; ++k)
            inside = (p - centres[k]).squaredNorm() <= radii[k] * radii[k];
          if (!inside) continue;
          mass += dm;
          moment += dm * p;
          // A cell's own inertia (h^2/6 per axis pair) keeps coarse grids honest.
          second += point_inertia(p, dm) + dm * h * h / 6.0 * Mat3::Identity();
        }
  }
  const Vec3 com = moment / mass;
  const Mat3 about_com = second - point_inertia(com, mass);
  return from_mass_properties(centres, radii, mass, com, about_com);
}

ClumpTemplate ClumpTemplate::sphere(double radius, double density) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw std::invalid_argument("clump template: sphere radius must be > 0 (got " + std::to_string(radius) + ")");
  if (!(density > 0.0)) throw std::invalid_argument("clump template: density must be > 0");
  // Analytic, so the three moments are bitwise equal and the integrator can
  // take its isotropic path.
  ClumpTemplate t;
  t.offsets = {Vec3::Zero()};
  t.radii = {radius};
  t.mass = density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  t.inertia = Vec3::Constant(0.4 * t.mass * radius * radius);
  return t;
}

}  // namespace regolith
