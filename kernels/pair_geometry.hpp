// What both pair passes (kernels/pair_force_pass.hpp, kernels/pair_force_batch.hpp)
// read first for each candidate pair: the two centres and radii, and the second
// element's state asked for a few pairs ahead. One definition, so that the two
// passes do the same operations and give the same bits.
#pragma once

#include "engine/contact_store.hpp"
#include "kernels/body_view.hpp"
#include "kernels/prefetch.hpp"

#include <cstddef>
#include <span>

namespace regolith {

/// A candidate pair's centres and radii: d runs from the first element's centre
/// to the image of the second's that the pair's shift names.
struct PairReach {
  Vec3 xi, d;
  double ri, rj, touch, dist2;
};

inline PairReach pair_reach(const BodyView& view, ElementId i, ElementId j, const ImageShift& shift,
                            const Vec3& period) {
  const Vec3 xi = view.element_position[i];
  const Vec3 xj = view.element_position[j] + ContactStore::offset_of(shift, period);
  const Vec3 d = xj - xi;
  const double ri = view.element_radius[i];
  const double rj = view.element_radius[j];
  return {xi, d, ri, rj, ri + rj, d.squaredNorm()};
}

/// The same from the elements' records (the batched pass), by the same
/// operations on the same values.
inline PairReach pair_reach(const ElementRecord& a, const ElementRecord& b, const ImageShift& shift,
                            const Vec3& period) {
  const Vec3 xi(a.x, a.y, a.z);
  const Vec3 xj = Vec3(b.x, b.y, b.z) + ContactStore::offset_of(shift, period);
  const Vec3 d = xj - xi;
  return {xi, d, a.radius, b.radius, a.radius + b.radius, d.squaredNorm()};
}

/// Pair p + kPrefetchAhead's record of its second element, asked for now.
inline void prefetch_record_ahead(std::span<const ElementRecord> record, std::span<const ElementId> second,
                                  std::size_t p) {
  if (p + kPrefetchAhead >= second.size()) return;
  const char* r = reinterpret_cast<const char*>(&record[second[p + kPrefetchAhead]]);
  prefetch(*r);
  prefetch(*(r + 64));
}

/// Pair p + kPrefetchAhead's second element and its clump, asked for now: its
/// state is a gather that the hardware prefetcher cannot foresee.
inline void prefetch_second_ahead(const BodyView& view, std::span<const ElementId> second, std::size_t p) {
  if (p + kPrefetchAhead >= second.size()) return;
  const ElementId j = second[p + kPrefetchAhead];
  prefetch(view.element_position[j]);
  prefetch(view.element_radius[j]);
  const ClumpId c = view.element_owner[j];
  prefetch(view.clump_position[c]);
  prefetch(view.clump_velocity[c]);
  prefetch(view.clump_angular_velocity[c]);
}

}  // namespace regolith
