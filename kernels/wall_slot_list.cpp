#include "kernels/wall_slot_list.hpp"

#include <numeric>

namespace regolith {

void build_wall_slot_list(const Executor& exec, std::span<const Wall> walls, const WallSlotInput& in,
                          const WallSlotList& previous, WallSlotList& fresh) {
  const std::size_t n = in.position.size();
  const bool have_previous = previous.start.size() == n + 1;
  // Calls keep(w, old) for each wall w the element gets a slot for, in wall
  // order, old being its slot in `previous` or -1; returns the count.
  const auto each_slot = [&](std::size_t e, auto&& keep) {
    const double margin = 2.0 * in.clump_margin[in.owner[e]];
    std::uint32_t old = have_previous ? previous.start[e] : 0;
    const std::uint32_t old_end = have_previous ? previous.start[e + 1] : 0;
    std::uint32_t count = 0;
    for (std::uint32_t w = 0; w < walls.size(); ++w) {
      while (old < old_end && previous.wall[old] < w) ++old;
      const bool had = old < old_end && previous.wall[old] == w;
      if ((had && previous.live[old]) || walls[w].may_touch(in.position[e], in.radius[e], margin)) {
        keep(w, had ? std::int64_t{old} : std::int64_t{-1});
        ++count;
      }
    }
    return count;
  };
  fresh.start.assign(n + 1, 0);
  exec.for_each(n, 4096, [&](std::size_t e) { fresh.start[e + 1] = each_slot(e, [](std::uint32_t, std::int64_t) {}); });
  std::partial_sum(fresh.start.begin(), fresh.start.end(), fresh.start.begin());
  const std::size_t slots = fresh.start[n];
  fresh.wall.resize(slots);
  fresh.force.resize(slots);
  fresh.torque.resize(slots);
  fresh.tangential_spring.resize(slots);
  fresh.rolling_torque.resize(fresh.keeps_rolling_torque ? slots : 0);
  fresh.live.resize(slots);
  const bool copy_rolling = fresh.keeps_rolling_torque && previous.keeps_rolling_torque;
  exec.for_each(n, 4096, [&](std::size_t e) {
    std::uint32_t k = fresh.start[e];
    each_slot(e, [&](std::uint32_t w, std::int64_t old) {
      fresh.wall[k] = w;
      const bool had = old >= 0;
      const auto o = static_cast<std::size_t>(had ? old : 0);
      fresh.force[k] = had ? previous.force[o] : Vec3(Vec3::Zero());
      fresh.torque[k] = had ? previous.torque[o] : Vec3(Vec3::Zero());
      fresh.tangential_spring[k] = had ? previous.tangential_spring[o] : Vec3(Vec3::Zero());
      if (fresh.keeps_rolling_torque)
        fresh.rolling_torque[k] = had && copy_rolling ? previous.rolling_torque[o] : Vec3(Vec3::Zero());
      fresh.live[k] = had ? previous.live[o] : 0;
      ++k;
    });
  });
}

DenseWallTables dense_wall_tables(const WallSlotList& slots, std::size_t walls, std::size_t elements) {
  const std::size_t dense = walls * elements;
  DenseWallTables out;
  out.force.assign(dense, Vec3::Zero());
  out.torque.assign(dense, Vec3::Zero());
  out.tangential_spring.assign(dense, Vec3::Zero());
  out.rolling_torque.assign(slots.keeps_rolling_torque ? dense : 0, Vec3::Zero());
  for (std::size_t e = 0; e < elements; ++e)
    for (std::uint32_t k = slots.start[e]; k < slots.start[e + 1]; ++k) {
      const std::size_t at = slots.wall[k] * elements + e;
      out.force[at] = slots.force[k];
      out.torque[at] = slots.torque[k];
      out.tangential_spring[at] = slots.tangential_spring[k];
      if (slots.keeps_rolling_torque) out.rolling_torque[at] = slots.rolling_torque[k];
    }
  return out;
}

WallSlotList wall_slots_of_dense(const DenseWallTables& dense, std::size_t walls, std::size_t elements,
                                 bool keeps_rolling_torque) {
  const bool rolling_given = dense.rolling_torque.size() == walls * elements;
  WallSlotList all;
  all.keeps_rolling_torque = keeps_rolling_torque;
  all.start.resize(elements + 1);
  for (std::size_t e = 0; e <= elements; ++e) all.start[e] = static_cast<std::uint32_t>(e * walls);
  for (std::size_t e = 0; e < elements; ++e)
    for (std::uint32_t w = 0; w < walls; ++w) {
      const std::size_t at = w * elements + e;
      const Vec3 rolling = keeps_rolling_torque && rolling_given ? dense.rolling_torque[at] : Vec3(Vec3::Zero());
      all.wall.push_back(w);
      all.force.push_back(dense.force[at]);
      all.torque.push_back(dense.torque[at]);
      all.tangential_spring.push_back(dense.tangential_spring[at]);
      if (keeps_rolling_torque) all.rolling_torque.push_back(rolling);
      const bool zero = dense.force[at].isZero(0.0) && dense.torque[at].isZero(0.0) &&
                        dense.tangential_spring[at].isZero(0.0) && rolling.isZero(0.0);
      all.live.push_back(zero ? 0 : 1);
    }
  return all;
}

}  // namespace regolith
