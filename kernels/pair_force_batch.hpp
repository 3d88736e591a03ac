// The pair pass in batches, for contact laws that can be run lane by lane. A
// scalar loop walks a range of clumps' rows, tests each pair for touch and
// notes the touching ones, and what they need is gathered into a small
// structure of arrays (the batch, on the stack); one loop then evaluates the
// whole batch, which the compiler runs several pairs at a time in vector
// registers, so the pairs' chains of square roots and divisions overlap; a
// last loop writes each pair's slots and history and adds its force and torque
// to its clump's row sums in list order. Each lane does the same IEEE
// operations as the pair-by-pair pass (kernels/pair_force_pass.hpp), so the
// results have the same bits, for any thread count.
#pragma once

#include "engine/contact_store.hpp"
#include "kernels/body_view.hpp"
#include "kernels/contact_law.hpp"
#include "kernels/pair_geometry.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace regolith {

/// Models whose pairs can exert a force while apart declare `acts_apart = true`,
/// an `apart_reach(geometry, params)` beyond which they cannot, and an
/// `apart(gap, geometry, kinematics, params)` returning the force on i.
template <class Model>
concept ActsApart = requires {
  requires Model::acts_apart;
};

/// Models that give their law for one lane of a batch:
/// `lane(params, dt, LaneContact&)`.
template <class Model>
concept HasLaneLaw = requires(const typename Model::Params& p, LaneContact& c) {
  Model::lane(p, 0.0, c);
};

/// Models that a batch can run: a lane law, no force apart, no rolling history.
template <class Model>
concept BatchedModel = HasLaneLaw<Model> && !ActsApart<Model> && !Model::keeps_rolling_torque;

/// Touching pairs per batch: 64 keep the batch (about 17 kB) in the L1 cache.
inline constexpr std::size_t kBatchPairs = 64;

/// A batch's gathered inputs and its outputs, one array per component.
struct PairBatch {
  ContactId pair[kBatchPairs];
  // In: centre offset j - i, the radii, each element's arm from its clump's
  // centre, each clump's velocity and angular velocity, the spring.
  alignas(64) double dx[kBatchPairs], dy[kBatchPairs], dz[kBatchPairs], dist2[kBatchPairs];
  alignas(64) double ri[kBatchPairs], rj[kBatchPairs];
  alignas(64) double aix[kBatchPairs], aiy[kBatchPairs], aiz[kBatchPairs];
  alignas(64) double ajx[kBatchPairs], ajy[kBatchPairs], ajz[kBatchPairs];
  alignas(64) double vix[kBatchPairs], viy[kBatchPairs], viz[kBatchPairs];
  alignas(64) double vjx[kBatchPairs], vjy[kBatchPairs], vjz[kBatchPairs];
  alignas(64) double wix[kBatchPairs], wiy[kBatchPairs], wiz[kBatchPairs];
  alignas(64) double wjx[kBatchPairs], wjy[kBatchPairs], wjz[kBatchPairs];
  // In and out: the spring.
  alignas(64) double sx[kBatchPairs], sy[kBatchPairs], sz[kBatchPairs];
  // Out: the force on i, the torques on j's clump and on i's, about their centres.
  alignas(64) double fx[kBatchPairs], fy[kBatchPairs], fz[kBatchPairs];
  alignas(64) double tjx[kBatchPairs], tjy[kBatchPairs], tjz[kBatchPairs];
  alignas(64) double tix[kBatchPairs], tiy[kBatchPairs], tiz[kBatchPairs];
};

/// Lanes [0, n) of the batch: geometry, surface velocities and the law, in the
/// order of the pair-by-pair pass.
template <class Model>
inline void evaluate_batch(PairBatch& b, std::size_t n, const typename Model::Params& params, double dt) {
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC ivdep
#endif
  for (std::size_t k = 0; k < n; ++k) {
    const double dist = std::sqrt(b.dist2[k]);
    const double inverse = 1.0 / dist;
    const double nx = b.dx[k] * inverse, ny = b.dy[k] * inverse, nz = b.dz[k] * inverse;
    const double overlap = (b.ri[k] + b.rj[k]) - dist;
    // Contact point halfway through the overlap; levers from each clump's centre.
    const double arm_i = b.ri[k] - 0.5 * overlap;
    const double arm_j = b.rj[k] - 0.5 * overlap;
    const double lix = b.aix[k] + arm_i * nx, liy = b.aiy[k] + arm_i * ny, liz = b.aiz[k] + arm_i * nz;
    const double ljx = b.ajx[k] - arm_j * nx, ljy = b.ajy[k] - arm_j * ny, ljz = b.ajz[k] - arm_j * nz;
    // v + w x lever on each side.
    const double uix = b.vix[k] + (b.wiy[k] * liz - b.wiz[k] * liy);
    const double uiy = b.viy[k] + (b.wiz[k] * lix - b.wix[k] * liz);
    const double uiz = b.viz[k] + (b.wix[k] * liy - b.wiy[k] * lix);
    const double ujx = b.vjx[k] + (b.wjy[k] * ljz - b.wjz[k] * ljy);
    const double ujy = b.vjy[k] + (b.wjz[k] * ljx - b.wjx[k] * ljz);
    const double ujz = b.vjz[k] + (b.wjx[k] * ljy - b.wjy[k] * ljx);
    LaneContact c{nx, ny, nz, overlap, ujx - uix, ujy - uiy, ujz - uiz, b.sx[k], b.sy[k], b.sz[k], 0.0, 0.0, 0.0};
    Model::lane(params, dt, c);
    b.sx[k] = c.sx;
    b.sy[k] = c.sy;
    b.sz[k] = c.sz;
    b.fx[k] = c.fx;
    b.fy[k] = c.fy;
    b.fz[k] = c.fz;
    // On j: F x lever_j (minus a zero couple); on i: lever_i x F (plus it).
    b.tjx[k] = c.fy * ljz - c.fz * ljy;
    b.tjy[k] = c.fz * ljx - c.fx * ljz;
    b.tjz[k] = c.fx * ljy - c.fy * ljx;
    b.tix[k] = (liy * c.fz - liz * c.fy) + 0.0;
    b.tiy[k] = (liz * c.fx - lix * c.fz) + 0.0;
    b.tiz[k] = (lix * c.fy - liy * c.fx) + 0.0;
  }
}

/// Lane n's arms, velocities and angular velocities from the records of its
/// two elements, value by value.
inline void copy_record_motion(PairBatch& b, std::size_t n, const ElementRecord& ei, const ElementRecord& ej) {
  b.aix[n] = ei.ax, b.aiy[n] = ei.ay, b.aiz[n] = ei.az;
  b.ajx[n] = ej.ax, b.ajy[n] = ej.ay, b.ajz[n] = ej.az;
  b.vix[n] = ei.vx, b.viy[n] = ei.vy, b.viz[n] = ei.vz;
  b.vjx[n] = ej.vx, b.vjy[n] = ej.vy, b.vjz[n] = ej.vz;
  b.wix[n] = ei.wx, b.wiy[n] = ei.wy, b.wiz[n] = ei.wz;
  b.wjx[n] = ej.wx, b.wjy[n] = ej.wy, b.wjz[n] = ej.wz;
}

/// Lane n's arms, velocities and angular velocities for elements i and j (xi:
/// i's centre), from the elements' records or from the element and clump arrays.
template <bool kRecords>
inline void gather_lane_motion(PairBatch& b, std::size_t n, const BodyView& view, ElementId i, ElementId j,
                               const Vec3& xi) {
  if constexpr (kRecords) {
    copy_record_motion(b, n, view.element_record[i], view.element_record[j]);
  } else {
    const ClumpId ci = view.element_owner[i];
    const ClumpId cj = view.element_owner[j];
    const Vec3 ai = xi - view.clump_position[ci];
    const Vec3 aj = view.element_position[j] - view.clump_position[cj];
    const Vec3& vi = view.clump_velocity[ci];
    const Vec3& vj = view.clump_velocity[cj];
    const Vec3& wi = view.clump_angular_velocity[ci];
    const Vec3& wj = view.clump_angular_velocity[cj];
    b.aix[n] = ai.x(), b.aiy[n] = ai.y(), b.aiz[n] = ai.z();
    b.ajx[n] = aj.x(), b.ajy[n] = aj.y(), b.ajz[n] = aj.z();
    b.vix[n] = vi.x(), b.viy[n] = vi.y(), b.viz[n] = vi.z();
    b.vjx[n] = vj.x(), b.vjy[n] = vj.y(), b.vjz[n] = vj.z();
    b.wix[n] = wi.x(), b.wiy[n] = wi.y(), b.wiz[n] = wi.z();
    b.wjx[n] = wj.x(), b.wjy[n] = wj.y(), b.wjz[n] = wj.z();
  }
}

/// Lanes [k, k + 4)'s arms, velocities and angular velocities from the records
/// of their first (ri) or second (rj) elements, as gather_lane_motion copies
/// them. A record's velocity, angular velocity and arm lie in its second and
/// third quarters, so each is four loads of four doubles, transposed in
/// registers and stored as four lanes: about a quarter of the instructions of
/// copying the 18 values one by one, the bulk of the batched pass's gathers
/// (docs/benchmark-history.md, twenty-seventh round). Copies only: the same bits.
inline void gather_four_lanes_motion(PairBatch& b, std::size_t k, const ElementRecord* const (&ri)[4],
                                     const ElementRecord* const (&rj)[4]) {
#if defined(__AVX2__)
  // The quarters read below: 32-byte aligned, velocity to angular velocity's x
  // in the second, the rest of the angular velocity and the arm's x and y in the third.
  static_assert(alignof(ElementRecord) % 32 == 0 && offsetof(ElementRecord, vx) == 32 &&
                offsetof(ElementRecord, wx) == 56 && offsetof(ElementRecord, wy) == 64 &&
                offsetof(ElementRecord, ay) == 88 && offsetof(ElementRecord, az) == 96);
  const auto side = [k](const ElementRecord* const(&r)[4], double* vx, double* vy, double* vz, double* wx, double* wy,
                        double* wz, double* ax, double* ay, double* az) {
    // The four doubles from member `from` on, of each of the four records, as four lanes of c0 ... c3.
    const auto transpose_store = [k](double ElementRecord::*from, const ElementRecord* const(&rec)[4], double* c0,
                                     double* c1, double* c2, double* c3) {
      const auto load = [from](const ElementRecord* e) { return _mm256_load_pd(&(e->*from)); };
      const __m256d r0 = load(rec[0]), r1 = load(rec[1]), r2 = load(rec[2]), r3 = load(rec[3]);
      const __m256d lo01 = _mm256_unpacklo_pd(r0, r1), hi01 = _mm256_unpackhi_pd(r0, r1);
      const __m256d lo23 = _mm256_unpacklo_pd(r2, r3), hi23 = _mm256_unpackhi_pd(r2, r3);
      _mm256_store_pd(c0 + k, _mm256_permute2f128_pd(lo01, lo23, 0x20));
      _mm256_store_pd(c1 + k, _mm256_permute2f128_pd(hi01, hi23, 0x20));
      _mm256_store_pd(c2 + k, _mm256_permute2f128_pd(lo01, lo23, 0x31));
      _mm256_store_pd(c3 + k, _mm256_permute2f128_pd(hi01, hi23, 0x31));
    };
    transpose_store(&ElementRecord::vx, r, vx, vy, vz, wx);
    transpose_store(&ElementRecord::wy, r, wy, wz, ax, ay);
    for (std::size_t m = 0; m < 4; ++m) az[k + m] = r[m]->az;
  };
  side(ri, b.vix, b.viy, b.viz, b.wix, b.wiy, b.wiz, b.aix, b.aiy, b.aiz);
  side(rj, b.vjx, b.vjy, b.vjz, b.wjx, b.wjy, b.wjz, b.ajx, b.ajy, b.ajz);
#else
  for (std::size_t m = 0; m < 4; ++m) copy_record_motion(b, k + m, *ri[m], *rj[m]);
#endif
}

/// The rows of clumps [begin, end) in batches, for the clump row sums only (the
/// element sums go through the pair-by-pair pass). kRecords: the elements'
/// state is read from body.element_record, which must be current; otherwise
/// from the element and clump arrays.
template <class Model, bool kRecords>
[[gnu::flatten]] void pair_force_batched_rows(std::size_t begin, std::size_t end, const BodyView& body,
                                              const typename Model::Params& model_params, double dt,
                                              ContactStore& contacts, const ClumpRanges& clumps,
                                              std::span<Vec3> clump_force, std::span<Vec3> clump_torque) {
  const typename Model::Params params = model_params;
  const BodyView view = body;
  const std::span<const ElementId> first(contacts.first), second(contacts.second);
  const std::span<const ContactId> row_start(contacts.row_start);
  const std::span<const ImageShift> image_shift(contacts.image_shift);
  const Vec3 period = contacts.period;
  const std::span<Vec3> spring(contacts.tangential_spring);
  const std::span<Vec3> force_on_first(contacts.force_on_first), torque_on_second(contacts.torque_on_second);
  const std::span<std::uint8_t> live(contacts.slots_live);
  if (begin == end) return;
  const auto rows_end = [&](std::size_t c) { return row_start[clumps.first_element[c] + clumps.element_count[c]]; };
  const std::size_t pairs_end = rows_end(end - 1);

  PairBatch b;
  // The clump whose rows the next touching pair belongs to, and its sums so far.
  std::size_t c = begin;
  std::size_t c_end = rows_end(c);
  Vec3 sum_force = Vec3::Zero(), sum_torque = Vec3::Zero();
  const auto close_clumps_before = [&](std::size_t p) {
    while (p >= c_end) {
      clump_force[c] = sum_force;
      clump_torque[c] = sum_torque;
      sum_force.setZero();
      sum_torque.setZero();
      if (++c == end) return;
      c_end = rows_end(c);
    }
  };
  // A parting pair's zeros: written once, when it parts (live[p] set).
  const auto release = [&](std::size_t p) {
    live[p] = 0;
    spring[p].setZero();
    force_on_first[p].setZero();
    torque_on_second[p].setZero();
  };
  // Lane n's inputs: pair p of elements i and j, whose reach is r.
  // Lane n's inputs but the elements' motion: pair p, whose reach is r.
  const auto fill_geometry = [&](std::size_t n, std::size_t p, const PairReach& r) {
    b.pair[n] = static_cast<ContactId>(p);
    b.dx[n] = r.d.x(), b.dy[n] = r.d.y(), b.dz[n] = r.d.z(), b.dist2[n] = r.dist2;
    b.ri[n] = r.ri, b.rj[n] = r.rj;
    const Vec3& s = spring[p];
    b.sx[n] = s.x(), b.sy[n] = s.y(), b.sz[n] = s.z();
  };
  const auto fill_lane = [&](std::size_t n, std::size_t p, ElementId i, ElementId j, const PairReach& r) {
    fill_geometry(n, p, r);
    gather_lane_motion<kRecords>(b, n, view, i, j, r.xi);
  };
  std::size_t p = row_start[clumps.first_element[begin]];
  while (p < pairs_end) {
    // Up to kBatchPairs touching pairs, in list order.
    std::size_t n = 0;
    if constexpr (kRecords) {
      // Beds of spheres: about one candidate in three is apart, and a branch on
      // touching would be missed about that often; once the records leave the
      // cache, each miss also holds back the gathers of the pairs after it. So
      // the scan has no branch on touching: it notes every pair in lane n and
      // counts the lane only if the pair touches. The counted lanes are then
      // filled from the records the scan brought in, their reach computed
      // again (the same operations on the same values). On B1 at 30,000
      // spheres this makes the pair pass 18-23% faster; at 3,000, in the
      // cache, 3-5% slower (benchmark-history.md, twenty-fifth round).
      for (; p < pairs_end && n < kBatchPairs; ++p) {
        prefetch_record_ahead(view.element_record, second, p);
        const PairReach r =
            pair_reach(view.element_record[first[p]], view.element_record[second[p]], image_shift[p], period);
        const bool touching = r.dist2 < r.touch * r.touch;
        b.pair[n] = static_cast<ContactId>(p);
        // Bitwise, so that the compiler tests the rare parting, not touching.
        if ((static_cast<unsigned>(!touching) & live[p]) != 0) [[unlikely]]
          release(p);
        n += touching ? 1 : 0;
      }
      // The counted lanes' geometry and springs one by one, their motion four
      // lanes at a time (the last few one by one).
      const std::size_t whole = n - n % 4;
      for (std::size_t k = 0; k < n; ++k) {
        const ContactId q = b.pair[k];
        const ElementId i = first[q], j = second[q];
        const PairReach r = pair_reach(view.element_record[i], view.element_record[j], image_shift[q], period);
        fill_geometry(k, q, r);
        if (k >= whole) gather_lane_motion<kRecords>(b, k, view, i, j, r.xi);
      }
      for (std::size_t k = 0; k < whole; k += 4) {
        const ElementRecord* const ri[4] = {
            &view.element_record[first[b.pair[k]]], &view.element_record[first[b.pair[k + 1]]],
            &view.element_record[first[b.pair[k + 2]]], &view.element_record[first[b.pair[k + 3]]]};
        const ElementRecord* const rj[4] = {
            &view.element_record[second[b.pair[k]]], &view.element_record[second[b.pair[k + 1]]],
            &view.element_record[second[b.pair[k + 2]]], &view.element_record[second[b.pair[k + 3]]]};
        gather_four_lanes_motion(b, k, ri, rj);
      }
    } else {
      // Beds of clumps: four candidates in five are apart, and the branch
      // predicts well enough. The scan above makes B2's pair pass 11-18%
      // faster at one thread, no faster at two, and 12-30% slower at 3,000
      // elements.
      for (; p < pairs_end && n < kBatchPairs; ++p) {
        const ElementId i = first[p], j = second[p];
        prefetch_second_ahead(view, second, p);
        const PairReach r = pair_reach(view, i, j, image_shift[p], period);
        if (r.dist2 >= r.touch * r.touch) {
          if (live[p]) release(p);
          continue;
        }
        fill_lane(n++, p, i, j, r);
      }
    }
    evaluate_batch<Model>(b, n, params, dt);
    for (std::size_t k = 0; k < n; ++k) {
      const ContactId q = b.pair[k];
      live[q] = 1;
      spring[q] = Vec3(b.sx[k], b.sy[k], b.sz[k]);
      const Vec3 force(b.fx[k], b.fy[k], b.fz[k]);
      force_on_first[q] = force;
      torque_on_second[q] = Vec3(b.tjx[k], b.tjy[k], b.tjz[k]);
      close_clumps_before(q);
      sum_force += force;
      sum_torque += Vec3(b.tix[k], b.tiy[k], b.tiz[k]);
    }
  }
  // The clumps after the last touching pair: every clump's rows end by pairs_end.
  close_clumps_before(pairs_end);
}

/// pair_force_batched_rows, from the elements' records where body has them
/// (one per element, current), else from the arrays.
template <class Model>
void pair_force_batched_range(std::size_t begin, std::size_t end, const BodyView& body,
                              const typename Model::Params& params, double dt, ContactStore& contacts,
                              const ClumpRanges& clumps, std::span<Vec3> clump_force, std::span<Vec3> clump_torque) {
  if (body.has_element_records())
    pair_force_batched_rows<Model, true>(begin, end, body, params, dt, contacts, clumps, clump_force, clump_torque);
  else
    pair_force_batched_rows<Model, false>(begin, end, body, params, dt, contacts, clumps, clump_force, clump_torque);
}

}  // namespace regolith
