#include "preprocessing/watershed.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <vector>

namespace regolith::prep {
namespace {

constexpr std::uint32_t kQueued = std::numeric_limits<std::uint32_t>::max();

// The 6 face neighbours of voxel `at` inside the volume, found with two
// divisions (the hot loops visit every voxel's neighbours once or twice).
struct FaceNeighbours {
  std::array<std::size_t, 6> at{};
  int count = 0;
  FaceNeighbours(const Dims& d, std::size_t i) {
    const std::size_t row = i / d.nx, x = i - row * d.nx;
    const std::size_t z = row / d.ny, y = row - z * d.ny;
    const std::size_t sy = d.nx, sz = d.nx * d.ny;
    if (x > 0) at[count++] = i - 1;
    if (x + 1 < d.nx) at[count++] = i + 1;
    if (y > 0) at[count++] = i - sy;
    if (y + 1 < d.ny) at[count++] = i + sy;
    if (z > 0) at[count++] = i - sz;
    if (z + 1 < d.nz) at[count++] = i + sz;
  }
};

template <class F>
void for_face_neighbours(const Dims& d, std::size_t i, F&& f) {
  const FaceNeighbours nb(d, i);
  for (int k = 0; k < nb.count; ++k) f(nb.at[k]);
}

// Grayscale reconstruction by dilation of `marker` under `mask_f` (Vincent's
// hybrid raster / FIFO algorithm), 6-connected, in place on marker.
// Distances in 1/16 voxel as 16-bit integers: exact comparisons for the
// plateaus of the reconstruction at 2 bytes per voxel (distances up to 4095
// voxels; deeper ones saturate).
constexpr double kDepthScale = 16.0;
template <class S>
std::uint16_t fixed_depth(S squared) {
  return static_cast<std::uint16_t>(
      std::min(65535.0, std::round(kDepthScale * std::sqrt(static_cast<double>(squared)))));
}

// The ceiling is the fixed-point distance, taken on the fly from the squared
// distance map so that no second volume is held.
template <class S>
void reconstruct_by_dilation(const std::vector<S>& squared, std::vector<std::uint16_t>& j, const Dims& d) {
  auto mask_f = [&](std::size_t i) { return fixed_depth(squared[i]); };
  auto scan = [&](bool forward, std::deque<std::uint32_t>* fifo) {
    const std::size_t sy = d.nx, sz = d.nx * d.ny;
    for (std::size_t kz = 0; kz < d.nz; ++kz)
      for (std::size_t ky = 0; ky < d.ny; ++ky)
        for (std::size_t kx = 0; kx < d.nx; ++kx) {
          const std::size_t z = forward ? kz : d.nz - 1 - kz, y = forward ? ky : d.ny - 1 - ky,
                            x = forward ? kx : d.nx - 1 - kx;
          const std::size_t at = (z * d.ny + y) * d.nx + x;
          if (squared[at] == 0) continue;
          std::uint16_t best = j[at];
          // Neighbours already visited in this scan direction.
          if (forward) {
            if (x > 0) best = std::max(best, j[at - 1]);
            if (y > 0) best = std::max(best, j[at - sy]);
            if (z > 0) best = std::max(best, j[at - sz]);
          } else {
            if (x + 1 < d.nx) best = std::max(best, j[at + 1]);
            if (y + 1 < d.ny) best = std::max(best, j[at + sy]);
            if (z + 1 < d.nz) best = std::max(best, j[at + sz]);
          }
          j[at] = std::min(best, mask_f(at));
          if (!fifo) continue;
          bool push = false;
          auto check = [&](std::size_t q) { push = push || (j[q] < j[at] && j[q] < mask_f(q)); };
          if (x + 1 < d.nx) check(at + 1);
          if (y + 1 < d.ny) check(at + sy);
          if (z + 1 < d.nz) check(at + sz);
          if (push) fifo->push_back(static_cast<std::uint32_t>(at));
        }
  };
  scan(true, nullptr);
  std::deque<std::uint32_t> fifo;  // 32-bit voxel indices: segment() refuses larger volumes
  scan(false, &fifo);
  while (!fifo.empty()) {
    const std::size_t p = fifo.front();
    fifo.pop_front();
    for_face_neighbours(d, p, [&](std::size_t q) {
      if (j[q] < j[p] && mask_f(q) != j[q]) {
        j[q] = std::min(j[p], mask_f(q));
        fifo.push_back(static_cast<std::uint32_t>(q));
      }
    });
  }
}

}  // namespace

template <class S>
std::uint32_t hmaxima_markers(const Volume<S>& squared_distance, double h, LabelVolume& markers) {
  const Dims d = squared_distance.dims;
  const std::size_t n = d.count();
  std::vector<std::uint16_t> j(n);
  const int drop = static_cast<int>(std::round(kDepthScale * h));
  for (std::size_t i = 0; i < n; ++i)
    j[i] = static_cast<std::uint16_t>(std::max(0, fixed_depth(squared_distance.data[i]) - drop));
  reconstruct_by_dilation(squared_distance.data, j, d);

  // Regional maxima of j: plateaus (6-connected, equal value, > 0) with no
  // higher neighbour.
  markers = LabelVolume(d, squared_distance.voxel_size, 0);
  std::vector<std::size_t> plateau, stack;
  std::uint32_t next = 0;
  for (std::size_t start = 0; start < n; ++start) {
    if (j[start] == 0 || markers.data[start] != 0) continue;
    const std::uint16_t level = j[start];
    plateau.clear();
    stack.assign(1, start);
    markers.data[start] = kQueued;
    bool maximal = true;
    while (!stack.empty()) {
      const std::size_t p = stack.back();
      stack.pop_back();
      plateau.push_back(p);
      for_face_neighbours(d, p, [&](std::size_t q) {
        if (j[q] > level) maximal = false;
        if (j[q] == level && markers.data[q] == 0) {
          markers.data[q] = kQueued;
          stack.push_back(q);
        }
      });
    }
    // A plateau that is not a maximum is marked visited (kQueued - 1) and
    // cleared below.
    const std::uint32_t value = maximal ? ++next : kQueued - 1;
    for (std::size_t p : plateau) markers.data[p] = value;
  }
  for (std::uint32_t& m : markers.data)
    if (m == kQueued - 1) m = 0;
  return next;
}

template <class Relief>
std::uint32_t flood_from_markers(const Volume<Relief>& relief, LabelVolume& labels) {
  const Dims d = relief.dims;
  auto inside = [&](std::size_t i) { return relief.data[i] != 0; };
  const std::size_t n = d.count();
  Relief top = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (inside(i)) top = std::max(top, relief.data[i]);
  std::vector<std::vector<std::uint32_t>> bucket(static_cast<std::size_t>(top) + 1);
  std::uint32_t count = 0;
  for (std::size_t i = 0; i < n; ++i) count = std::max(count, labels.data[i] == kQueued ? 0 : labels.data[i]);
  auto enqueue = [&](std::size_t q, Relief level) {
    if (!inside(q) || labels.data[q] != 0) return;
    labels.data[q] = kQueued;
    bucket[std::min(relief.data[q], level)].push_back(static_cast<std::uint32_t>(q));
  };
  for (std::size_t i = 0; i < n; ++i)
    if (labels.data[i] != 0 && labels.data[i] != kQueued && inside(i))
      for_face_neighbours(d, i, [&](std::size_t q) { enqueue(q, top); });
  for (std::size_t level = bucket.size(); level-- > 0;) {
    auto& b = bucket[level];
    for (std::size_t k = 0; k < b.size(); ++k) {  // b grows while we walk it: FIFO
      const std::size_t q = b[k];
      const FaceNeighbours nb(d, q);
      std::uint32_t label = 0;
      for (int m = 0; m < nb.count && !label; ++m) {
        const std::uint32_t l = labels.data[nb.at[m]];
        if (l != 0 && l != kQueued) label = l;
      }
      labels.data[q] = label;
      for (int m = 0; m < nb.count; ++m) enqueue(nb.at[m], static_cast<Relief>(level));
    }
    std::vector<std::uint32_t>().swap(b);
  }
  // Components no marker reached get labels of their own, in raster order of
  // their first voxel, filled in place (no second label volume).
  std::uint32_t total = count;
  std::vector<std::uint32_t> stack;
  for (std::size_t i = 0; i < n; ++i) {
    if (!inside(i) || labels.data[i] != 0) continue;
    labels.data[i] = ++total;
    stack.assign(1, static_cast<std::uint32_t>(i));
    while (!stack.empty()) {
      const std::size_t p = stack.back();
      stack.pop_back();
      for_face_neighbours(d, p, [&](std::size_t q) {
        if (!inside(q) || labels.data[q] != 0) return;
        labels.data[q] = total;
        stack.push_back(static_cast<std::uint32_t>(q));
      });
    }
  }
  return total;
}

template std::uint32_t flood_from_markers(const Volume<std::uint32_t>&, LabelVolume&);
template std::uint32_t flood_from_markers(const Volume<std::uint16_t>&, LabelVolume&);
template std::uint32_t flood_from_markers(const Volume<std::uint8_t>&, LabelVolume&);
template std::uint32_t hmaxima_markers(const Volume<std::uint32_t>&, double, LabelVolume&);
template std::uint32_t hmaxima_markers(const Volume<std::uint16_t>&, double, LabelVolume&);

}  // namespace regolith::prep
