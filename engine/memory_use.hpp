// What a Simulation holds in memory, by part: the bytes its arrays have reserved
// (capacity, not size), so a user can see where memory per element and per
// contact goes and a benchmark can report it exactly, without the noise of a
// process's peak RSS (allocator slack, transient scratch, loading).
#pragma once

#include <cstddef>
#include <vector>

namespace regolith {

struct MemoryUse {
  std::size_t elements = 0;        // element store and the positions at the last rebuild
  std::size_t clumps = 0;          // clump store (a lone sphere is a clump too)
  std::size_t walls = 0;           // per element and wall: force, torque, history, flags
  std::size_t contacts = 0;        // the current candidate-pair list
  std::size_t spare_contacts = 0;  // the pairs of the previous list with history, for the merge
  std::size_t grid = 0;            // cell grid and its cell-sorted copies

  std::size_t total() const { return elements + clumps + walls + contacts + spare_contacts + grid; }
};

template <class... T>
std::size_t reserved_bytes(const std::vector<T>&... v) {
  return (std::size_t{0} + ... + (v.capacity() * sizeof(T)));
}

/// Gives back the slack of vectors grown element by element.
template <class... V>
void shrink_each(V&... v) {
  (v.shrink_to_fit(), ...);
}

}  // namespace regolith
