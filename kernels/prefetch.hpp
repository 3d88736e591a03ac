// Software prefetch for the kernels' gathers. The pair pass reads each pair's
// second element and its clump at indices that the hardware prefetcher cannot
// foresee; asking for them a few pairs ahead lets the cache misses overlap the
// pairs in between. A prefetch changes no value, so the results keep their bits.
#pragma once

#include <cstddef>

namespace regolith {

/// Pairs ahead: 4, 8 and 16 were measured alike in the spheres' pair pass
/// (docs/benchmark-history.md, nineteenth round).
inline constexpr std::size_t kPrefetchAhead = 8;

/// The cache line holding x, for reading, into every cache level.
template <class T>
inline void prefetch(const T& x) {
  __builtin_prefetch(&x, 0, 3);
}

}  // namespace regolith
