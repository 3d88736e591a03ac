// Phantom geometry: deposition of grains into the vessel, truth labels and the
// partial-volume solid fraction. Grain shapes are in phantom_shapes.cpp,
// imaging and the grain table in phantom_imaging.cpp.
#include "preprocessing/phantom.hpp"
#include "preprocessing/phantom_shapes.hpp"

#include "engine/parallel.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>

namespace regolith::prep {
namespace {

using namespace phantom_detail;

struct Run {
  int y, z, x0, x1;  // voxels x0..x1, relative to the grain's anchor
};
struct Column {
  int x, y, z0, z1;  // lowest and highest voxel of the grain in this column
};

// A grain rasterized relative to an integer anchor: shape coordinates are
// anchor-relative, a voxel centre (i + 0.5, j + 0.5, k + 0.5) inside the shape
// belongs to the grain.
struct Grain {
  Shape shape;
  bool necked = false;
  std::vector<Run> runs;
  std::vector<Column> columns;
  std::vector<std::array<int, 3>> surface;  // voxels with a 26-neighbour outside the grain
  std::array<int, 3> anchor{};              // in the deposition domain
  std::array<int, 2> lo{}, hi{};            // x and y range of the columns
  double xy_radius = 0;                     // of the vertices around the centroid
};

void rasterize(Grain& g) {
  Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
  for (const Lobe& lobe : g.shape) lo = lo.cwiseMin(lobe.lo), hi = hi.cwiseMax(lobe.hi);
  const std::array<int, 3> first{static_cast<int>(std::ceil(lo.x() - 0.5)), static_cast<int>(std::ceil(lo.y() - 0.5)),
                                 static_cast<int>(std::ceil(lo.z() - 0.5))};
  const std::array<int, 3> last{static_cast<int>(std::floor(hi.x() - 0.5)), static_cast<int>(std::floor(hi.y() - 0.5)),
                                static_cast<int>(std::floor(hi.z() - 0.5))};
  Spans spans;
  for (int z = first[2]; z <= last[2]; ++z)
    for (int y = first[1]; y <= last[1]; ++y) {
      const int count = shape_spans(g.shape, y + 0.5, z + 0.5, spans);
      for (int s = 0; s < count; ++s) {
        const int x0 = static_cast<int>(std::ceil(spans[s].first - 0.5));
        const int x1 = static_cast<int>(std::floor(spans[s].second - 0.5));
        if (x0 <= x1) g.runs.push_back({y, z, x0, x1});
      }
    }
  // Dense mask with a margin of one voxel for the surface and the columns.
  const int bx = last[0] - first[0] + 3, by = last[1] - first[1] + 3, bz = last[2] - first[2] + 3;
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(bx) * by * bz, 0);
  const auto at = [&](int x, int y, int z) -> std::uint8_t& {
    return mask[(static_cast<std::size_t>(z - first[2] + 1) * by + (y - first[1] + 1)) * bx + (x - first[0] + 1)];
  };
  for (const Run& r : g.runs)
    for (int x = r.x0; x <= r.x1; ++x) at(x, r.y, r.z) = 1;
  std::vector<std::uint8_t> interior = mask, copy;  // eroded by the 3x3x3 cube, one axis at a time
  for (const std::size_t stride : {std::size_t{1}, static_cast<std::size_t>(bx), static_cast<std::size_t>(bx) * by}) {
    copy = interior;
    for (std::size_t i = stride; i + stride < copy.size(); ++i)
      interior[i] = copy[i - stride] & copy[i] & copy[i + stride];
  }
  for (int y = first[1]; y <= last[1]; ++y)
    for (int x = first[0]; x <= last[0]; ++x) {
      Column c{x, y, std::numeric_limits<int>::max(), std::numeric_limits<int>::min()};
      for (int z = first[2]; z <= last[2]; ++z) {
        const std::uint8_t& m = at(x, y, z);
        if (!m) continue;
        c.z0 = std::min(c.z0, z), c.z1 = std::max(c.z1, z);
        if (!interior[static_cast<std::size_t>(&m - mask.data())]) g.surface.push_back({x, y, z});
      }
      if (c.z0 <= c.z1) g.columns.push_back(c);
    }
  g.lo = {first[0], first[1]};
  g.hi = {last[0], last[1]};
  std::sort(g.columns.begin(), g.columns.end(), [](const Column& a, const Column& b) { return a.z0 < b.z0; });
}

// Drops grains one by one into the vessel. A grain lands where a vertical drop
// onto the height map of what is already there puts it, then rolls downhill: it
// moves to the lowest landing place within two voxels while that is lower (with
// a short random walk across plateaus), and finally slides down one voxel at a
// time, straight or diagonally, while such a move is free (under overhangs).
// Every move keeps it free, so grains never overlap, and it stops in contact.
class Deposit {
 public:
  Deposit(const PhantomSpec& spec, int pad)
      : plateau_steps_(static_cast<int>(2.0 * spec.mean_diameter_vox)),
        nx_(static_cast<int>(spec.dims.nx)),
        ny_(static_cast<int>(spec.dims.ny)),
        nz_(static_cast<int>(spec.dims.nz) + 2 * pad),
        vessel_(phantom_vessel(spec)),
        has_vessel_(spec.vessel),
        occupied_(static_cast<std::size_t>(nx_) * ny_ * nz_, 0),
        blocked_(static_cast<std::size_t>(nx_) * ny_, 0),
        height_(static_cast<std::size_t>(nx_) * ny_, 0) {
    if (!has_vessel_) return;
    const double allowed = vessel_.inner_radius - 1.0;
    for (int y = 0; y < ny_; ++y)
      for (int x = 0; x < nx_; ++x)
        if (std::hypot(x + 0.5 - vessel_.cx, y + 0.5 - vessel_.cy) > allowed) {
          blocked_[column(x, y)] = 1;
          height_[column(x, y)] = kBlocked;  // no landing there
        }
  }

  // Finds where the grain comes to rest; false if it does not fit in the domain.
  bool settle(Grain& g, Rng& rng) const {
    if (!horizontal_position(g, rng)) return false;
    int& ax = g.anchor[0];
    int& ay = g.anchor[1];
    int& az = g.anchor[2];
    // Roll downhill over the landing heights of nearby drop positions.
    az = landing_height(g, ax, ay);
    int plateau = plateau_steps_;
    for (int step = 0; step < 4 * (nx_ + ny_); ++step) {
      int best = az, bx = ax, by = ay, ties = 0;
      std::array<std::array<int, 2>, (2 * kReach + 1) * (2 * kReach + 1)> level{};
      for (int dy = -kReach; dy <= kReach; ++dy)
        for (int dx = -kReach; dx <= kReach; ++dx) {
          const int h = landing_height(g, ax + dx, ay + dy, az);
          if (h < best) best = h, bx = ax + dx, by = ay + dy;
          if (h == az && (dx != 0 || dy != 0)) level[static_cast<std::size_t>(ties++)] = {ax + dx, ay + dy};
        }
      if (best < az) {
        ax = bx, ay = by, az = best;
      } else if (ties > 0 && plateau-- > 0) {
        const auto& next = level[static_cast<std::size_t>(rng.integer(0, ties - 1))];
        ax = next[0], ay = next[1];
      } else {
        break;
      }
    }
    std::array<int, 8> order{0, 1, 2, 3, 4, 5, 6, 7};
    static constexpr std::array<std::array<int, 2>, 8> kSlides{
        {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};
    for (int step = 0; step < nz_; ++step) {
      if (free(g, ax, ay, az - 1)) {
        --az;
        continue;
      }
      for (int i = 7; i > 0; --i) std::swap(order[i], order[rng.integer(0, i)]);
      bool moved = false;
      for (int i = 0; i < 8 && !moved; ++i) {
        const auto [dx, dy] = kSlides[order[i]];
        if (free(g, ax + dx, ay + dy, az - 1)) ax += dx, ay += dy, --az, moved = true;
      }
      if (!moved) break;
    }
    for (const Column& c : g.columns)
      if (c.z1 + az >= nz_) return false;
    return true;
  }

  void commit(const Grain& g) {
    const auto [ax, ay, az] = g.anchor;
    for (const Run& r : g.runs)
      for (int x = r.x0; x <= r.x1; ++x) occupied_[voxel(x + ax, r.y + ay, r.z + az)] = 1;
    for (const Column& c : g.columns) {
      int& h = height_[column(c.x + ax, c.y + ay)];
      h = std::max(h, c.z1 + az + 1);
    }
  }

 private:
  std::size_t column(int x, int y) const { return static_cast<std::size_t>(y) * nx_ + x; }
  std::size_t voxel(int x, int y, int z) const { return static_cast<std::size_t>(z) * nx_ * ny_ + column(x, y); }

  // Anchor z where the grain lands when dropped from above at (ax, ay); INT_MAX
  // where a column is outside the domain or the vessel. Any value above `limit`
  // may be returned as soon as the landing height is known to exceed it.
  int landing_height(const Grain& g, int ax, int ay, int limit = std::numeric_limits<int>::max()) const {
    if (g.lo[0] + ax < 0 || g.lo[1] + ay < 0 || g.hi[0] + ax >= nx_ || g.hi[1] + ay >= ny_)
      return std::numeric_limits<int>::max();
    int az = std::numeric_limits<int>::min();
    for (const Column& c : g.columns) {  // lowest columns first: they usually decide
      az = std::max(az, height_[column(c.x + ax, c.y + ay)] - c.z0);
      if (az > limit) break;
    }
    return az;
  }

  // Chooses the anchor's x and y so that every column of the grain is allowed.
  bool horizontal_position(Grain& g, Rng& rng) const {
    for (int attempt = 0; attempt < 20; ++attempt) {
      if (has_vessel_) {
        const double r = std::max(0.0, vessel_.inner_radius - 1.0 - g.xy_radius) * std::sqrt(rng.uniform());
        const double phi = 2.0 * std::numbers::pi * rng.uniform();
        g.anchor[0] = static_cast<int>(std::floor(vessel_.cx + r * std::cos(phi)));
        g.anchor[1] = static_cast<int>(std::floor(vessel_.cy + r * std::sin(phi)));
      } else {
        g.anchor[0] = rng.integer(0, nx_ - 1);
        g.anchor[1] = rng.integer(0, ny_ - 1);
      }
      bool fits = true;
      for (std::size_t i = 0; i < g.columns.size() && fits; ++i) {
        const int x = g.columns[i].x + g.anchor[0], y = g.columns[i].y + g.anchor[1];
        fits = x >= 0 && y >= 0 && x < nx_ && y < ny_ && !blocked_[column(x, y)];
      }
      if (fits) return true;
    }
    return false;
  }

  // Whether the grain, one voxel step away from a free position, is free at the
  // anchor (ax, ay, az): only its surface voxels can meet anything new.
  bool free(const Grain& g, int ax, int ay, int az) const {
    for (const auto& s : g.surface) {
      const int x = s[0] + ax, y = s[1] + ay, z = s[2] + az;
      if (x < 0 || y < 0 || z < 0 || x >= nx_ || y >= ny_ || blocked_[column(x, y)]) return false;
      if (z < nz_ && occupied_[voxel(x, y, z)]) return false;
    }
    return true;
  }

  static constexpr int kReach = 2;  // of the downhill search, voxels
  static constexpr int kBlocked = std::numeric_limits<int>::max() / 4;
  int plateau_steps_, nx_, ny_, nz_;
  PhantomVessel vessel_;
  bool has_vessel_;
  std::vector<std::uint8_t> occupied_, blocked_;
  std::vector<int> height_;  // per column: one above the highest occupied voxel
};

void check(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("make_phantom: ") + what);
}

void add_coverage(float* row, int nx, double a, double b, double weight) {
  a = std::max(a, 0.0), b = std::min(b, static_cast<double>(nx));
  if (a >= b) return;
  const int i0 = static_cast<int>(a), i1 = std::min(static_cast<int>(b), nx - 1);
  if (i0 == i1) {
    row[i0] += static_cast<float>(weight * (b - a));
    return;
  }
  row[i0] += static_cast<float>(weight * (i0 + 1 - a));
  for (int i = i0 + 1; i < i1; ++i) row[i] += static_cast<float>(weight);
  row[i1] += static_cast<float>(weight * (b - i1));
}

}  // namespace

PhantomVessel phantom_vessel(const PhantomSpec& spec) {
  PhantomVessel v;
  v.cx = 0.5 * static_cast<double>(spec.dims.nx);
  v.cy = 0.5 * static_cast<double>(spec.dims.ny);
  v.inner_radius = spec.vessel_inner_radius_frac * static_cast<double>(std::min(spec.dims.nx, spec.dims.ny));
  v.outer_radius = v.inner_radius + spec.vessel_thickness_vox;
  return v;
}

Phantom make_phantom(const PhantomSpec& spec) {
  const Dims& dims = spec.dims;
  check(dims.nx > 0 && dims.ny > 0 && dims.nz > 0 && dims.count() < (std::size_t{1} << 34),
        "dims must be 1..2^34 voxels");
  check(spec.mean_diameter_vox >= 2.0, "mean_diameter_vox must be >= 2");
  check(spec.diameter_cv >= 0.0 && spec.diameter_cv <= 1.0, "diameter_cv must be in [0, 1]");
  check(spec.necked_fraction >= 0.0 && spec.necked_fraction <= 1.0, "necked_fraction must be in [0, 1]");
  check(spec.supersample >= 1 && spec.supersample <= 16, "supersample must be 1..16");
  check(spec.blur_sigma_vox >= 0.0 && spec.noise_sd >= 0.0, "blur_sigma_vox and noise_sd must be >= 0");
  check(spec.cupping >= 0.0 && spec.cupping < 1.0, "cupping must be in [0, 1)");
  const PhantomVessel vessel = phantom_vessel(spec);
  check(!spec.vessel || (spec.vessel_thickness_vox >= 0.0 && vessel.inner_radius > spec.mean_diameter_vox),
        "the vessel's inner radius must exceed the mean grain diameter");

  // Deposition in a domain taller than the field of view by `pad` at both ends,
  // so that grains are cut by the top and bottom faces as in a real scan.
  Rng rng(spec.seed);
  const int pad = static_cast<int>(std::ceil(1.5 * spec.mean_diameter_vox));
  const int nz = static_cast<int>(dims.nz);
  Deposit deposit(spec, pad);
  const double sigma2 = std::log1p(spec.diameter_cv * spec.diameter_cv);
  std::vector<Grain> grains;
  std::size_t in_view = 0;
  constexpr int trials = 3;
  for (int failures = 0, attempts = 0; failures < 20 && attempts < 200000; ++attempts) {
    if (spec.max_grains != 0 && in_view >= spec.max_grains) break;
    const double z = std::clamp(rng.normal(), -2.5, 2.5);
    const double diameter = spec.mean_diameter_vox * std::exp(std::sqrt(sigma2) * z - 0.5 * sigma2);
    // The lowest resting place of a few random orientations: grains settle flat.
    const bool necked = rng.uniform() < spec.necked_fraction;
    const Shape shape = grain_shape(rng, diameter, necked);
    Grain g;
    double lowest = kInf;
    for (int trial = 0; trial < trials; ++trial) {
      Grain t;
      t.necked = necked;
      t.shape = shape;
      const Vec3 offset(rng.uniform(), rng.uniform(), rng.uniform());  // sub-voxel position
      transform(t.shape, trial == 0 ? Mat3::Identity() : rng.rotation(), offset);
      for (const Lobe& lobe : t.shape)
        for (const Vec3& v : lobe.vertices)
          t.xy_radius = std::max(t.xy_radius, std::hypot(v.x() - offset.x(), v.y() - offset.y()) + 1.0);
      rasterize(t);
      if (t.runs.empty() || !deposit.settle(t, rng)) continue;
      if (t.anchor[2] + offset.z() < lowest) lowest = t.anchor[2] + offset.z(), g = std::move(t);
    }
    if (lowest == kInf) {
      ++failures;
      continue;
    }
    deposit.commit(g);
    failures = 0;
    int z0 = std::numeric_limits<int>::max(), z1 = std::numeric_limits<int>::min();
    for (const Column& c : g.columns) z0 = std::min(z0, c.z0), z1 = std::max(z1, c.z1);
    if (z1 + g.anchor[2] - pad >= 0 && z0 + g.anchor[2] - pad < nz) ++in_view;
    grains.push_back(std::move(g));
  }

  // Truth labels in deposition order; grains wholly outside the view get none.
  Phantom phantom;
  phantom.truth = LabelVolume(dims, spec.voxel_size, 0);
  std::vector<bool> necked;
  for (const Grain& g : grains) {
    bool any = false;
    const auto label = static_cast<std::uint32_t>(necked.size() + 1);
    for (const Run& r : g.runs) {
      const int z = r.z + g.anchor[2] - pad;
      if (z < 0 || z >= nz) continue;
      any = true;
      const auto y = static_cast<std::size_t>(r.y + g.anchor[1]);
      for (int x = r.x0; x <= r.x1; ++x)
        phantom.truth.at(static_cast<std::size_t>(x + g.anchor[0]), y, static_cast<std::size_t>(z)) = label;
    }
    if (any) necked.push_back(g.necked);
  }

  // Solid fraction: exact along x, supersample^2 lines across each voxel's y, z.
  Volume<float> fraction(dims, spec.voxel_size, 0.0f);
  const int nx = static_cast<int>(dims.nx), ny = static_cast<int>(dims.ny);
  if (spec.supersample == 1) {
    for (std::size_t i = 0; i < fraction.size(); ++i) fraction.data[i] = phantom.truth.data[i] != 0 ? 1.0f : 0.0f;
  } else {
    std::vector<std::vector<std::uint32_t>> per_slice(dims.nz);
    for (std::size_t k = 0; k < grains.size(); ++k) {
      double lo = kInf, hi = -kInf;
      for (const Lobe& lobe : grains[k].shape) lo = std::min(lo, lobe.lo.z()), hi = std::max(hi, lobe.hi.z());
      const double shift = grains[k].anchor[2] - pad;
      const int z0 = std::max(0, static_cast<int>(std::floor(lo + shift)));
      const int z1 = std::min(nz - 1, static_cast<int>(std::floor(hi + shift)));
      for (int z = z0; z <= z1; ++z) per_slice[static_cast<std::size_t>(z)].push_back(static_cast<std::uint32_t>(k));
    }
    const int s = spec.supersample;
    const double weight = 1.0 / (s * s);
    Executor().for_range(static_cast<std::size_t>(nz), 1, [&](std::size_t range_begin, std::size_t range_end) {
      const IndexRange<int> range{range_begin, range_end};
      Spans spans;
      for (int z = range.begin(); z != range.end(); ++z)
        for (int y = 0; y < ny; ++y) {
          float* row = &fraction.at(0, static_cast<std::size_t>(y), static_cast<std::size_t>(z));
          for (const std::uint32_t k : per_slice[static_cast<std::size_t>(z)]) {
            const Grain& g = grains[k];
            const double ly = y - g.anchor[1], lz = z - g.anchor[2] + pad;
            for (int sz = 0; sz < s; ++sz)
              for (int sy = 0; sy < s; ++sy) {
                const int count = shape_spans(g.shape, ly + (sy + 0.5) / s, lz + (sz + 0.5) / s, spans);
                for (int i = 0; i < count; ++i)
                  add_coverage(row, nx, spans[i].first + g.anchor[0], spans[i].second + g.anchor[0], weight);
              }
          }
          for (int x = 0; x < nx; ++x) row[x] = std::min(row[x], 1.0f);
        }
    });
  }
  grains.clear();
  grains.shrink_to_fit();

  phantom.gray = image_phantom(spec, std::move(fraction));
  phantom.grains = measure_phantom_grains(phantom.truth);
  for (std::size_t k = 0; k < phantom.grains.size() && k < necked.size(); ++k) phantom.grains[k].necked = necked[k];
  return phantom;
}

}  // namespace regolith::prep
