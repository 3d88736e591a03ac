// Angular grain shapes of the synthetic phantom: convex hulls of random points
// on ellipsoids whose axis ratios follow the paper's Table 1, stretched to the
// drawn ratios, and two-lobed necked grains.
#include "preprocessing/phantom_shapes.hpp"

#include <algorithm>

namespace regolith::prep::phantom_detail {
namespace {

void set_bounds(Lobe& lobe) {
  lobe.lo = Vec3::Constant(kInf);
  lobe.hi = Vec3::Constant(-kInf);
  for (const Vec3& v : lobe.vertices) {
    lobe.lo = lobe.lo.cwiseMin(v);
    lobe.hi = lobe.hi.cwiseMax(v);
  }
}

// Convex hull of points in general position, as face planes: every triple whose
// plane has all points on one side is a face.
Lobe hull(std::vector<Vec3> points) {
  Lobe lobe;
  double scale = 0.0;
  for (const Vec3& p : points) scale = std::max(scale, p.norm());
  const double eps = 1e-9 * scale;
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        Vec3 normal = (points[j] - points[i]).cross(points[k] - points[i]);
        const double length = normal.norm();
        if (length <= 1e-12 * scale * scale) continue;
        normal /= length;
        double d = normal.dot(points[i]);
        bool above = false, below = false;
        for (std::size_t m = 0; m < n && !(above && below); ++m) {
          const double s = normal.dot(points[m]) - d;
          above = above || s > eps;
          below = below || s < -eps;
        }
        if (above && below) continue;
        if (above) normal = -normal, d = -d;
        lobe.planes.push_back({normal.x(), normal.y(), normal.z(), d});
      }
  lobe.vertices = std::move(points);
  set_bounds(lobe);
  return lobe;
}

// Extent [x0, x1] of a lobe on the line through (., y, z) along x.
bool lobe_span(const Lobe& lobe, double y, double z, double& x0, double& x1) {
  if (y < lobe.lo.y() || y > lobe.hi.y() || z < lobe.lo.z() || z > lobe.hi.z()) return false;
  x0 = -kInf;
  x1 = kInf;
  for (const Plane& p : lobe.planes) {
    const double r = p.d - p.ny * y - p.nz * z;
    if (p.nx > 1e-12)
      x1 = std::min(x1, r / p.nx);
    else if (p.nx < -1e-12)
      x0 = std::max(x0, r / p.nx);
    else if (r < 0.0)
      return false;
  }
  return x0 < x1;
}

// The disjoint, sorted spans of a shape on a line along x; returns their count.
}  // namespace

int shape_spans(const Shape& shape, double y, double z, Spans& out) {
  int count = 0;
  for (const Lobe& lobe : shape) {
    double a = 0, b = 0;
    if (!lobe_span(lobe, y, z, a, b)) continue;
    if (count == 1 && a <= out[0].second && b >= out[0].first) {
      out[0] = {std::min(a, out[0].first), std::max(b, out[0].second)};
    } else {
      out[count++] = {a, b};
    }
  }
  if (count == 2 && out[1].first < out[0].first) std::swap(out[0], out[1]);
  return count;
}

void transform(Lobe& lobe, const Mat3& a, const Vec3& t) {  // p -> a p + t
  const Mat3 normal_map = a.inverse().transpose();
  for (Vec3& v : lobe.vertices) v = a * v + t;
  for (Plane& p : lobe.planes) {
    const Vec3 n = normal_map * Vec3(p.nx, p.ny, p.nz);
    const double length = n.norm(), d = p.d + n.dot(t);
    p = {n.x() / length, n.y() / length, n.z() / length, d / length};
  }
  set_bounds(lobe);
}

void transform(Shape& shape, const Mat3& a, const Vec3& t) {
  for (Lobe& lobe : shape) transform(lobe, a, t);
}

struct Moments {
  double volume = 0;
  Vec3 centroid = Vec3::Zero();
  Mat3 covariance = Mat3::Zero();
};

// Volume, centroid and covariance of a shape: exact along x, midpoint rule on a
// cells x cells grid of lines across y and z.
Moments moments(const Shape& shape, int cells = 32) {
  Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
  for (const Lobe& lobe : shape) lo = lo.cwiseMin(lobe.lo), hi = hi.cwiseMax(lobe.hi);
  const double dy = (hi.y() - lo.y()) / cells, dz = (hi.z() - lo.z()) / cells;
  double m0 = 0;
  Vec3 m1 = Vec3::Zero();
  Mat3 m2 = Mat3::Zero();
  Spans spans;
  for (int iz = 0; iz < cells; ++iz)
    for (int iy = 0; iy < cells; ++iy) {
      const double y = lo.y() + (iy + 0.5) * dy, z = lo.z() + (iz + 0.5) * dz;
      const int count = shape_spans(shape, y, z, spans);
      for (int s = 0; s < count; ++s) {
        const auto [a, b] = spans[s];
        const double l = b - a, sx = (b * b - a * a) / 2, sxx = (b * b * b - a * a * a) / 3;
        m0 += l;
        m1 += Vec3(sx, y * l, z * l);
        m2(0, 0) += sxx, m2(0, 1) += y * sx, m2(0, 2) += z * sx;
        m2(1, 1) += y * y * l, m2(1, 2) += y * z * l, m2(2, 2) += z * z * l;
      }
    }
  m2(1, 0) = m2(0, 1), m2(2, 0) = m2(0, 2), m2(2, 1) = m2(1, 2);
  Moments m;
  m.volume = m0 * dy * dz;
  m.centroid = m1 / m0;
  m.covariance = m2 / m0 - m.centroid * m.centroid.transpose();
  return m;
}

double table1_ratio(Rng& rng, double mean, double sd) { return std::clamp(mean + sd * rng.normal(), 0.3, 1.0); }

Lobe random_lobe(Rng& rng, double b_over_a, double c_over_b) {
  const Vec3 axes(1.0, b_over_a, b_over_a * c_over_b);
  std::vector<Vec3> points(static_cast<std::size_t>(rng.integer(20, 32)));
  for (Vec3& p : points) p = axes.cwiseProduct(rng.direction());
  return hull(std::move(points));
}

// A grain of the given equivalent diameter, centred on its centroid at the
// origin, randomly oriented, whose second moments have exactly the drawn Table 1
// axis ratios (a stretch along its principal axes). A necked grain is two rounder
// lobes overlapping slightly before that stretch.
Shape grain_shape(Rng& rng, double diameter, bool necked) {
  const double ba = table1_ratio(rng, kBaMean, kBaSd), cb = table1_ratio(rng, kCbMean, kCbSd);
  Shape shape;
  if (!necked) {
    shape.push_back(random_lobe(rng, ba, cb));
  } else {
    for (int k = 0; k < 2; ++k) {
      Shape lobe{random_lobe(rng, table1_ratio(rng, 0.85, 0.1), table1_ratio(rng, 0.85, 0.1))};
      const Mat3 a = (k == 0 ? 1.0 : rng.uniform(0.7, 1.0)) * rng.rotation();
      transform(lobe, a, -a * moments(lobe, 24).centroid);
      shape.push_back(std::move(lobe[0]));
    }
    // Centres apart by a share of the lobes' reach along the x axis through them,
    // so that they overlap near the axis and the cross-section narrows there.
    double a0 = 0, b0 = 0, a1 = 0, b1 = 0;
    lobe_span(shape[0], 0.0, 0.0, a0, b0);
    lobe_span(shape[1], 0.0, 0.0, a1, b1);
    transform(shape[1], Mat3::Identity(), Vec3(rng.uniform(0.88, 0.94) * (b0 - a1), 0, 0));
  }
  const Moments m = moments(shape);
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(m.covariance);  // ascending eigenvalues
  const Vec3 target(ba * cb, ba, 1.0);
  Vec3 stretch = Vec3::Ones();
  for (int i = 0; i < 3; ++i) stretch[i] = target[i] / std::sqrt(std::max(eig.eigenvalues()[i], 1e-12));
  const Mat3 a = eig.eigenvectors() * stretch.asDiagonal() * eig.eigenvectors().transpose();
  const double volume = m.volume * stretch.prod();
  const double scale = std::cbrt(std::numbers::pi / 6.0 * diameter * diameter * diameter / volume);
  const Mat3 full = rng.rotation() * (scale * a);
  transform(shape, full, -full * m.centroid);
  return shape;
}

}  // namespace regolith::prep::phantom_detail
