// Phantom imaging (vessel wall, gray levels, blur, cupping, rings, noise, 8-bit)
// and the grain table measured from a label volume.
#include "preprocessing/grain_measure.hpp"
#include "preprocessing/phantom.hpp"

#include "engine/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>

namespace regolith::prep {
namespace {

std::uint64_t mix(std::uint64_t x) {  // splitmix64 finaliser
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double unit(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

// Two independent standard normal deviates for pair i, whatever the order of evaluation.
std::pair<double, double> gaussian_pair(std::uint64_t key, std::size_t i) {
  const double u1 = 1.0 - unit(mix(key + 2 * i)), u2 = unit(mix(key + 2 * i + 1));
  const double r = std::sqrt(-2.0 * std::log(u1)), t = 2.0 * std::numbers::pi * u2;
  return {r * std::cos(t), r * std::sin(t)};
}

// Share of the pixel column (x, y) inside the wall: exact along x, s lines across y.
std::vector<float> wall_fraction(const PhantomSpec& spec) {
  const PhantomVessel v = phantom_vessel(spec);
  const int nx = static_cast<int>(spec.dims.nx), ny = static_cast<int>(spec.dims.ny), s = spec.supersample;
  std::vector<float> wall(static_cast<std::size_t>(nx) * ny, 0.0f);
  const auto cover = [&](float* row, double a, double b, double weight) {
    for (int x = std::max(0, static_cast<int>(std::floor(a))); x < nx && x < b; ++x)
      row[x] += static_cast<float>(weight * std::max(0.0, std::min(b, x + 1.0) - std::max(a, static_cast<double>(x))));
  };
  for (int y = 0; y < ny; ++y) {
    float* row = &wall[static_cast<std::size_t>(y) * nx];
    if (s == 1) {
      for (int x = 0; x < nx; ++x) {
        const double r = std::hypot(x + 0.5 - v.cx, y + 0.5 - v.cy);
        row[x] = r >= v.inner_radius && r < v.outer_radius ? 1.0f : 0.0f;
      }
      continue;
    }
    for (int sy = 0; sy < s; ++sy) {
      const double dy = y + (sy + 0.5) / s - v.cy;
      if (std::abs(dy) >= v.outer_radius) continue;
      const double xo = std::sqrt(v.outer_radius * v.outer_radius - dy * dy);
      if (std::abs(dy) >= v.inner_radius) {
        cover(row, v.cx - xo, v.cx + xo, 1.0 / s);
      } else {
        const double xi = std::sqrt(v.inner_radius * v.inner_radius - dy * dy);
        cover(row, v.cx - xo, v.cx - xi, 1.0 / s);
        cover(row, v.cx + xi, v.cx + xo, 1.0 / s);
      }
    }
  }
  return wall;
}

// In-place separable Gaussian blur, edges replicated.
void blur(std::vector<float>& data, const Dims& d, double sigma) {
  const int r = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<float> w(static_cast<std::size_t>(2 * r + 1));
  double sum = 0;
  for (int k = -r; k <= r; ++k) sum += std::exp(-0.5 * k * k / (sigma * sigma));
  for (int k = -r; k <= r; ++k)
    w[static_cast<std::size_t>(k + r)] = static_cast<float>(std::exp(-0.5 * k * k / (sigma * sigma)) / sum);
  const int nx = static_cast<int>(d.nx), ny = static_cast<int>(d.ny), nz = static_cast<int>(d.nz);
  const auto clamp = [](int i, int n) { return std::clamp(i, 0, n - 1); };
  // x: every line of every slice.
  Executor().for_range(static_cast<std::size_t>(ny * nz), 1, [&](std::size_t range_begin, std::size_t range_end) {
    const IndexRange<int> range{range_begin, range_end};
    std::vector<float> line(static_cast<std::size_t>(nx));
    for (int l = range.begin(); l != range.end(); ++l) {
      float* p = &data[static_cast<std::size_t>(l) * nx];
      std::copy(p, p + nx, line.begin());
      for (int x = 0; x < nx; ++x) {
        float acc = 0;
        for (int k = -r; k <= r; ++k)
          acc += w[static_cast<std::size_t>(k + r)] * line[static_cast<std::size_t>(clamp(x + k, nx))];
        p[x] = acc;
      }
    }
  });
  // y and z: rows of x at a time; y within a slice, z within an (x, z) plane.
  const std::size_t plane = static_cast<std::size_t>(nx) * ny;
  for (const int axis : {1, 2}) {
    const int n = axis == 1 ? ny : nz, outer = axis == 1 ? nz : ny;
    const std::size_t stride = axis == 1 ? static_cast<std::size_t>(nx) : plane;
    const std::size_t base_step = axis == 1 ? plane : static_cast<std::size_t>(nx);
    Executor().for_range(static_cast<std::size_t>(outer), 1, [&](std::size_t range_begin, std::size_t range_end) {
      const IndexRange<int> range{range_begin, range_end};
      std::vector<float> copy(static_cast<std::size_t>(n) * nx);
      for (int o = range.begin(); o != range.end(); ++o) {
        float* base = &data[static_cast<std::size_t>(o) * base_step];
        for (int i = 0; i < n; ++i)
          std::copy(base + i * stride, base + i * stride + nx, &copy[static_cast<std::size_t>(i) * nx]);
        for (int i = 0; i < n; ++i) {
          float* out = base + i * stride;
          std::fill(out, out + nx, 0.0f);
          for (int k = -r; k <= r; ++k) {
            const float* in = &copy[static_cast<std::size_t>(clamp(i + k, n)) * nx];
            const float wk = w[static_cast<std::size_t>(k + r)];
            for (int x = 0; x < nx; ++x) out[x] += wk * in[x];
          }
        }
      }
    });
  }
}

}  // namespace

GrayVolume image_phantom(const PhantomSpec& spec, Volume<float> solid) {
  if (!(solid.dims == spec.dims))
    throw std::invalid_argument("image_phantom: solid fraction dims differ from the spec");
  const Dims& d = spec.dims;
  const std::size_t nx = d.nx, ny = d.ny, plane = nx * ny;
  const std::vector<float> wall = spec.vessel ? wall_fraction(spec) : std::vector<float>(plane, 0.0f);
  const float g_void = static_cast<float>(spec.gray_void), g_solid = static_cast<float>(spec.gray_solid);
  const float g_wall = static_cast<float>(spec.gray_vessel);
  Executor().for_range(static_cast<std::size_t>(d.nz), 1, [&](std::size_t range_begin, std::size_t range_end) {
    const IndexRange<std::size_t> range{range_begin, range_end};
    for (std::size_t z = range.begin(); z != range.end(); ++z)
      for (std::size_t i = 0; i < plane; ++i) {
        float& v = solid.data[z * plane + i];
        const float fw = std::min(wall[i], 1.0f), fs = std::clamp(v, 0.0f, 1.0f - fw);
        v = g_void + (g_solid - g_void) * fs + (g_wall - g_void) * fw;
      }
  });
  if (spec.blur_sigma_vox > 0.0) blur(solid.data, d, spec.blur_sigma_vox);

  // Radial artefacts: cupping factor and ring offset per (x, y).
  const PhantomVessel v = phantom_vessel(spec);
  const double cup_radius = spec.vessel ? v.inner_radius : 0.5 * static_cast<double>(std::min(d.nx, d.ny));
  std::vector<float> factor(plane, 1.0f), offset(plane, 0.0f);
  std::vector<double> rings;
  if (spec.ring_amplitude != 0.0) {
    std::mt19937_64 engine(mix(spec.seed ^ 0x72696e6773ull));  // "rings"
    const auto bins = static_cast<std::size_t>(std::hypot(v.cx + nx, v.cy + ny)) + 2;
    for (std::size_t k = 0; k < bins; ++k) {
      const double u = unit(engine()), sign = unit(engine()) < 0.5 ? -1.0 : 1.0, size = 0.5 + 0.5 * unit(engine());
      rings.push_back(u < 0.25 ? sign * size * spec.ring_amplitude : 0.0);
    }
  }
  for (std::size_t y = 0; y < ny; ++y)
    for (std::size_t x = 0; x < nx; ++x) {
      const double r = std::hypot(static_cast<double>(x) + 0.5 - v.cx, static_cast<double>(y) + 0.5 - v.cy);
      const double q = std::min(r / cup_radius, 1.0);
      factor[y * nx + x] = static_cast<float>(1.0 - spec.cupping * (1.0 - q * q));
      if (!rings.empty()) offset[y * nx + x] = static_cast<float>(rings[static_cast<std::size_t>(r)]);
    }

  GrayVolume gray;
  gray.dims = d;
  gray.voxel_size = spec.voxel_size;
  gray.bits = 8;
  gray.data.assign(d.count(), 0);
  const std::uint64_t key = mix(spec.seed ^ 0x6e6f697365ull);  // "noise"
  Executor().for_range(static_cast<std::size_t>(d.nz), 1, [&](std::size_t range_begin, std::size_t range_end) {
    const IndexRange<std::size_t> range{range_begin, range_end};
    for (std::size_t z = range.begin(); z != range.end(); ++z)
      for (std::size_t i = 0; i < plane; i += 2) {
        const auto [g0, g1] = spec.noise_sd > 0.0 ? gaussian_pair(key, z * plane + i) : std::pair{0.0, 0.0};
        for (std::size_t j = i; j < std::min(i + 2, plane); ++j) {
          const std::size_t n = z * plane + j;
          const double level = solid.data[n] * factor[j] + offset[j] + spec.noise_sd * (j == i ? g0 : g1);
          gray.data[n] = static_cast<std::uint16_t>(std::clamp(std::round(level), 0.0, 255.0));
        }
      }
  });
  return gray;
}

std::vector<PhantomGrain> measure_phantom_grains(const LabelVolume& labels) {
  // The same measures the segmentation reports (grain_measure.hpp), so truth and
  // result are compared like with like; one entry per label 1..max, in order.
  std::uint32_t max_label = 0;
  for (const std::uint32_t l : labels.data) max_label = std::max(max_label, l);
  std::vector<PhantomGrain> grains(max_label);
  for (std::uint32_t l = 1; l <= max_label; ++l) grains[l - 1].label = l;
  // A volume without a voxel size is measured in voxels (a copy; phantoms have one).
  LabelVolume unit_voxels;
  const LabelVolume* source = &labels;
  if (!(labels.voxel_size > 0.0)) {
    unit_voxels = labels;
    unit_voxels.voxel_size = 1.0;
    source = &unit_voxels;
  }
  const double voxel = source->voxel_size;
  for (const GrainMeasure& m : measure_grains(*source)) {
    PhantomGrain& g = grains[m.label - 1];
    g.voxels = m.voxels;
    g.equivalent_diameter_vox = m.equivalent_diameter / voxel;
    g.b_over_a = m.b_over_a;
    g.c_over_b = m.c_over_b;
    g.touches_border = m.touches_border;
  }
  return grains;
}

}  // namespace regolith::prep
