#include "preprocessing/watershed.hpp"

#include "preprocessing/connected_components.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <vector>

namespace regolith::prep {
namespace {

constexpr std::uint32_t kQueued = std::numeric_limits<std::uint32_t>::max();

// Visits the 6 face neighbours of voxel `at` inside the volume.
template <class F>
void for_face_neighbours(const Dims& d, std::size_t at, F&& f) {
  const std::size_t x = at % d.nx, y = (at / d.nx) % d.ny, z = at / (d.nx * d.ny);
  const std::size_t sy = d.nx, sz = d.nx * d.ny;
  if (x > 0) f(at - 1);
  if (x + 1 < d.nx) f(at + 1);
  if (y > 0) f(at - sy);
  if (y + 1 < d.ny) f(at + sy);
  if (z > 0) f(at - sz);
  if (z + 1 < d.nz) f(at + sz);
}

// Grayscale reconstruction by dilation of `marker` under `mask_f` (Vincent's
// hybrid raster / FIFO algorithm), 6-connected, in place on marker.
// The ceiling is sqrt of the squared distance map, taken on the fly so that no
// second float volume is held.
void reconstruct_by_dilation(const std::vector<std::uint32_t>& squared, std::vector<float>& j, const Dims& d) {
  const std::size_t n = d.count();
  auto mask_f = [&](std::size_t i) { return std::sqrt(static_cast<float>(squared[i])); };
  auto scan = [&](bool forward, std::deque<std::size_t>* fifo) {
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t at = forward ? k : n - 1 - k;
      if (squared[at] == 0) continue;
      const std::size_t x = at % d.nx, y = (at / d.nx) % d.ny, z = at / (d.nx * d.ny);
      float best = j[at];
      // Neighbours already visited in this scan direction.
      if (forward) {
        if (x > 0) best = std::max(best, j[at - 1]);
        if (y > 0) best = std::max(best, j[at - d.nx]);
        if (z > 0) best = std::max(best, j[at - d.nx * d.ny]);
      } else {
        if (x + 1 < d.nx) best = std::max(best, j[at + 1]);
        if (y + 1 < d.ny) best = std::max(best, j[at + d.nx]);
        if (z + 1 < d.nz) best = std::max(best, j[at + d.nx * d.ny]);
      }
      j[at] = std::min(best, mask_f(at));
      if (!fifo) continue;
      bool push = false;
      auto check = [&](std::size_t q) { push = push || (j[q] < j[at] && j[q] < mask_f(q)); };
      if (x + 1 < d.nx) check(at + 1);
      if (y + 1 < d.ny) check(at + d.nx);
      if (z + 1 < d.nz) check(at + d.nx * d.ny);
      if (push) fifo->push_back(at);
    }
  };
  scan(true, nullptr);
  std::deque<std::size_t> fifo;
  scan(false, &fifo);
  while (!fifo.empty()) {
    const std::size_t p = fifo.front();
    fifo.pop_front();
    for_face_neighbours(d, p, [&](std::size_t q) {
      if (j[q] < j[p] && mask_f(q) != j[q]) {
        j[q] = std::min(j[p], mask_f(q));
        fifo.push_back(q);
      }
    });
  }
}

}  // namespace

std::uint32_t hmaxima_markers(const Volume<std::uint32_t>& squared_distance, double h, LabelVolume& markers) {
  const Dims d = squared_distance.dims;
  const std::size_t n = d.count();
  std::vector<float> j(n);
  for (std::size_t i = 0; i < n; ++i)
    j[i] = std::max(0.0f, std::sqrt(static_cast<float>(squared_distance.data[i])) - static_cast<float>(h));
  reconstruct_by_dilation(squared_distance.data, j, d);

  // Regional maxima of j: plateaus (6-connected, equal value, > 0) with no
  // higher neighbour.
  markers = LabelVolume(d, squared_distance.voxel_size, 0);
  std::vector<std::size_t> plateau, stack;
  std::uint32_t next = 0;
  for (std::size_t start = 0; start < n; ++start) {
    if (j[start] <= 0.0f || markers.data[start] != 0) continue;
    const float level = j[start];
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
std::uint32_t flood_from_markers(const Volume<Relief>& relief, const MaskVolume& mask, LabelVolume& labels) {
  const Dims d = mask.dims;
  const std::size_t n = d.count();
  Relief top = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (mask.data[i]) top = std::max(top, relief.data[i]);
  std::vector<std::vector<std::uint32_t>> bucket(static_cast<std::size_t>(top) + 1);
  std::uint32_t count = 0;
  for (std::size_t i = 0; i < n; ++i) count = std::max(count, labels.data[i] == kQueued ? 0 : labels.data[i]);
  auto enqueue = [&](std::size_t q, Relief level) {
    if (!mask.data[q] || labels.data[q] != 0) return;
    labels.data[q] = kQueued;
    bucket[std::min(relief.data[q], level)].push_back(static_cast<std::uint32_t>(q));
  };
  for (std::size_t i = 0; i < n; ++i)
    if (labels.data[i] != 0 && labels.data[i] != kQueued && mask.data[i])
      for_face_neighbours(d, i, [&](std::size_t q) { enqueue(q, top); });
  for (std::size_t level = bucket.size(); level-- > 0;) {
    auto& b = bucket[level];
    for (std::size_t k = 0; k < b.size(); ++k) {  // b grows while we walk it: FIFO
      const std::size_t q = b[k];
      std::uint32_t label = 0;
      for_face_neighbours(d, q, [&](std::size_t r) {
        const std::uint32_t l = labels.data[r];
        if (!label && l != 0 && l != kQueued) label = l;
      });
      labels.data[q] = label;
      for_face_neighbours(d, q, [&](std::size_t r) { enqueue(r, static_cast<Relief>(level)); });
    }
    std::vector<std::uint32_t>().swap(b);
  }
  // Components no marker reached get labels of their own.
  MaskVolume left(d, mask.voxel_size, 0);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i)
    if (mask.data[i] && labels.data[i] == 0) left.data[i] = 1, any = true;
  if (!any) return count;
  LabelVolume extra;
  label_components(left, Neighbourhood::six, extra);
  for (std::size_t i = 0; i < n; ++i)
    if (extra.data[i]) {
      labels.data[i] = count + extra.data[i];
    }
  std::uint32_t total = count;
  for (std::uint32_t e : extra.data) total = std::max(total, count + e);
  return total;
}

template std::uint32_t flood_from_markers(const Volume<std::uint32_t>&, const MaskVolume&, LabelVolume&);
template std::uint32_t flood_from_markers(const Volume<std::uint8_t>&, const MaskVolume&, LabelVolume&);

}  // namespace regolith::prep
