#include "kernels/neighbor_list.hpp"

#include "engine/memory_use.hpp"
#include "kernels/candidate_search.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace regolith {
namespace {

// Sizes a buffer whose every entry the build overwrites. std::vector::resize
// may double the capacity when it grows; this reserves what is needed plus a
// sixteenth, so lists that breathe by a few pairs between rebuilds neither
// reallocate each time nor carry up to twice their size.
template <class T>
void size_for_overwrite(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n) {
    std::vector<T>().swap(v);
    v.reserve(n + n / 16);
  }
  v.resize(n);
}

/// A pair's image shift in a byte per axis (TBB passes the exception on).
ImageShift narrow_shift(const Image& shift) {
  ImageShift out{};
  for (int a = 0; a < 3; ++a) {
    if (shift[a] < -127 || shift[a] > 127)
      throw std::runtime_error(
          "contact detection: a pair spans more than 127 periods; the periodic box is far "
          "smaller than the contact cut-off");
    out[a] = static_cast<std::int8_t>(shift[a]);
  }
  return out;
}

}  // namespace

std::size_t CellGrid::reserved() const {
  auto bins = [](const CellBins& b) {
    return reserved_bytes(b.cell_of, b.wrap, b.cell_start, b.sorted, b.sorted_position, b.sorted_radius,
                          b.sorted_owner);
  };
  return bins(*this) + bins(clump_bins) +
         reserved_bytes(clump_first, clump_count, clump_centre, clump_bound, clump_id, near_start, near);
}

void bin_elements(const NeighborInput& in, const PeriodicBox& box, double min_cell_size, CellBins& grid) {
  const std::size_t n = in.position.size();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(std::numeric_limits<double>::lowest());
  for (std::size_t e = 0; e < n; ++e) {
    lo = lo.cwiseMin(in.position[e]);
    hi = hi.cwiseMax(in.position[e]);
  }
  if (n == 0) lo = hi = Vec3::Zero();
  if (!lo.allFinite() || !hi.allFinite())
    throw std::runtime_error("contact detection: an element position is not finite (the run has blown up)");

  // Keep the grid at most a few cells per element, whatever the spread of the
  // elements (a few escaping grains must not allocate a huge empty grid).
  const double max_cells = 8.0 * static_cast<double>(n) + 64.0;
  double cell = min_cell_size;
  for (int attempt = 0; attempt < 64; ++attempt) {
    double total = 1.0;
    for (int a = 0; a < 3; ++a) {
      const double extent = box.periodic[a] ? box.length(a) : hi[a] - lo[a];
      total *= std::max(1.0, std::floor(extent / cell));
    }
    if (total <= max_cells) break;
    cell *= 1.5;
  }
  for (int a = 0; a < 3; ++a) {
    if (box.periodic[a]) {
      const double length = box.length(a);
      grid.origin[a] = box.lo[a];
      grid.dims[a] = std::max(1, static_cast<int>(std::floor(length / cell)));
      grid.cell_size[a] = length / grid.dims[a];
      // A box thinner than the cut-off needs offsets beyond the next image.
      grid.reach[a] = std::max(1, static_cast<int>(std::ceil(min_cell_size / grid.cell_size[a] - 1e-12)));
    } else {
      const double extent = hi[a] - lo[a];
      grid.origin[a] = lo[a];
      grid.dims[a] = std::max(1, static_cast<int>(std::floor(extent / cell)));
      grid.cell_size[a] = std::max(extent / grid.dims[a], cell);
      grid.reach[a] = 1;
    }
  }

  const std::size_t cells = static_cast<std::size_t>(grid.dims[0]) * grid.dims[1] * grid.dims[2];
  grid.cell_of.resize(n);
  grid.wrap.resize(n);
  grid.cell_start.assign(cells + 1, 0);
  for (std::size_t e = 0; e < n; ++e) {
    const Image w = box.wrap_count(in.position[e]);
    const Vec3 x = in.position[e] - box.offset(w);
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a) {
      const int raw = static_cast<int>(std::floor((x[a] - grid.origin[a]) / grid.cell_size[a]));
      c[a] = std::clamp(raw, 0, grid.dims[a] - 1);
    }
    grid.wrap[e] = w;
    grid.cell_of[e] = static_cast<CellId>((static_cast<std::size_t>(c[2]) * grid.dims[1] + c[1]) * grid.dims[0] + c[0]);
    ++grid.cell_start[grid.cell_of[e] + 1];
  }
  std::partial_sum(grid.cell_start.begin(), grid.cell_start.end(), grid.cell_start.begin());
  grid.sorted.resize(n);
  std::vector<std::uint32_t> fill(grid.cell_start.begin(), grid.cell_start.end() - 1);
  for (std::size_t e = 0; e < n; ++e) grid.sorted[fill[grid.cell_of[e]]++] = static_cast<ElementId>(e);
  grid.sorted_position.resize(n);
  grid.sorted_radius.resize(n);
  grid.sorted_owner.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const ElementId e = grid.sorted[s];
    grid.sorted_position[s] = in.position[e] - box.offset(grid.wrap[e]);
    grid.sorted_radius[s] = in.radius[e];
    grid.sorted_owner[s] = in.owner[e];
  }
}

std::size_t PairHistory::reserved() const {
  return reserved_bytes(row_start, second, image_key, tangential_spring, rolling_torque);
}

void keep_pairs_with_history(const Executor& exec, const ContactStore& list, std::span<const ClumpId> owner,
                             std::span<const Image> clump_image, PairHistory& history) {
  const std::size_t n = list.row_start.empty() ? 0 : list.row_start.size() - 1;
  const bool rolling = list.keeps_rolling_torque && list.rolling_torque.size() == list.size();
  const auto carries = [&](std::size_t p) {
    return !list.tangential_spring[p].isZero(0.0) || (rolling && !list.rolling_torque[p].isZero(0.0));
  };
  // Rows in chunks: each chunk's kept pairs counted, then copied to their
  // place, both in parallel.
  constexpr std::size_t kChunk = 4096;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<ContactId> chunk_start(chunks + 1, 0);
  exec.for_each(chunks, 1, [&](std::size_t c) {
    ContactId kept = 0;
    for (ContactId p = list.row_start[c * kChunk]; p < list.row_start[std::min(n, (c + 1) * kChunk)]; ++p)
      kept += carries(p) ? 1 : 0;
    chunk_start[c + 1] = kept;
  });
  std::partial_sum(chunk_start.begin(), chunk_start.end(), chunk_start.begin());
  const std::size_t kept = chunk_start[chunks];
  history.keeps_rolling_torque = rolling;
  history.row_start.resize(n + 1);
  size_for_overwrite(history.second, kept);
  size_for_overwrite(history.image_key, kept);
  size_for_overwrite(history.tangential_spring, kept);
  size_for_overwrite(history.rolling_torque, rolling ? kept : 0);
  exec.for_each(chunks, 1, [&](std::size_t c) {
    ContactId k = chunk_start[c];
    for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
      history.row_start[i] = k;
      for (ContactId p = list.row_start[i]; p < list.row_start[i + 1]; ++p) {
        if (!carries(p)) continue;
        history.second[k] = list.second[p];
        history.image_key[k] =
            image_key(list.image_shift[p], clump_image[owner[i]], clump_image[owner[list.second[p]]]);
        history.tangential_spring[k] = list.tangential_spring[p];
        if (rolling) history.rolling_torque[k] = list.rolling_torque[p];
        ++k;
      }
    }
  });
  history.row_start[n] = static_cast<ContactId>(kept);
}

void build_contact_list(const Executor& exec, const NeighborInput& in, const PeriodicBox& box, double skin,
                        CellGrid& grid, const PairHistory& previous, ContactStore& fresh) {
  const std::size_t n = in.position.size();
  if (n >= std::numeric_limits<ElementId>::max())
    throw std::runtime_error("contact detection: too many elements (" + std::to_string(n) + ")");
  double max_radius = 0.0;
  for (double r : in.radius) max_radius = std::max(max_radius, r);

  const std::size_t chunks = (n + kCandidateChunk - 1) / kCandidateChunk;
  CandidateRows rows;
  rows.found.resize(chunks);
  rows.row_len.resize(chunks);
  for (std::size_t chunk = 0; chunk < chunks; ++chunk)
    rows.row_len[chunk].assign(std::min(n, (chunk + 1) * kCandidateChunk) - chunk * kCandidateChunk, 0);
  // Clumps of several elements on average are searched clump by clump first.
  const bool by_clump = 2 * in.clump_image.size() <= n && search_by_clump(exec, in, box, skin, grid, rows);
  if (!by_clump) search_by_element(exec, in, box, skin, max_radius, grid, rows);

  // Row offsets, then copy each chunk to its place.
  fresh.row_start.assign(n + 1, 0);
  for (std::size_t chunk = 0; chunk < chunks; ++chunk)
    for (std::size_t k = 0; k < rows.row_len[chunk].size(); ++k)
      fresh.row_start[chunk * kCandidateChunk + k + 1] = rows.row_len[chunk][k];
  std::partial_sum(fresh.row_start.begin(), fresh.row_start.end(), fresh.row_start.begin());
  const std::size_t pairs = fresh.row_start[n];
  if (pairs >= std::numeric_limits<ContactId>::max())
    throw std::runtime_error("contact detection: too many candidate pairs (" + std::to_string(pairs) + ")");
  size_for_overwrite(fresh.first, pairs);
  size_for_overwrite(fresh.second, pairs);
  size_for_overwrite(fresh.image_shift, pairs);
  fresh.period = box.periods();
  size_for_overwrite(fresh.tangential_spring, pairs);
  if (fresh.keeps_rolling_torque)
    size_for_overwrite(fresh.rolling_torque, pairs);
  else
    fresh.rolling_torque.clear();
  const bool merge_rolling = fresh.keeps_rolling_torque && previous.keeps_rolling_torque;
  for (auto* out : {&fresh.force_on_first, &fresh.torque_on_second}) size_for_overwrite(*out, pairs);
  size_for_overwrite(fresh.slots_live, pairs);

  const bool have_previous = previous.row_start.size() == n + 1;
  exec.for_each(chunks, 1, [&](std::size_t chunk) {
    const std::size_t begin = chunk * kCandidateChunk;
    const std::size_t end = std::min(n, begin + kCandidateChunk);
    std::size_t src = 0;
    for (std::size_t i = begin; i < end; ++i) {
      ContactId old = have_previous ? previous.row_start[i] : 0;
      const ContactId old_end = have_previous ? previous.row_start[i + 1] : 0;
      for (ContactId p = fresh.row_start[i]; p < fresh.row_start[i + 1]; ++p, ++src) {
        const Candidate& c = rows.found[chunk][src];
        fresh.first[p] = static_cast<ElementId>(i);
        fresh.second[p] = c.second;
        fresh.image_shift[p] = narrow_shift(c.shift);
        // Merge: both rows are sorted by (second, key).
        while (old < old_end && key_less(previous.second[old], previous.image_key[old], c.second, c.key)) ++old;
        const bool same = old < old_end && !key_less(c.second, c.key, previous.second[old], previous.image_key[old]);
        fresh.tangential_spring[p] = same ? previous.tangential_spring[old] : Vec3(Vec3::Zero());
        if (fresh.keeps_rolling_torque)
          fresh.rolling_torque[p] = same && merge_rolling ? previous.rolling_torque[old] : Vec3(Vec3::Zero());
        // Zero until the next pair pass writes them (in this parallel pass, not
        // a serial fill: a rebuild can come every few steps).
        fresh.force_on_first[p].setZero();
        fresh.torque_on_second[p].setZero();
        // A carried history is released by the next pass if the pair is apart.
        fresh.slots_live[p] = same ? 1 : 0;
      }
    }
  });

  fresh.index_columns();
}

void ContactStore::index_columns() {
  const std::size_t n = row_start.empty() ? 0 : row_start.size() - 1;
  const std::size_t pairs = size();
  column_start.assign(n + 1, 0);
  for (std::size_t p = 0; p < pairs; ++p) ++column_start[second[p] + 1];
  std::partial_sum(column_start.begin(), column_start.end(), column_start.begin());
  size_for_overwrite(column_pairs, pairs);
  std::vector<ContactId> fill(column_start.begin(), column_start.end() - 1);
  for (std::size_t p = 0; p < pairs; ++p) column_pairs[fill[second[p]]++] = static_cast<ContactId>(p);
}

}  // namespace regolith
