// The pair pass: data-parallel over clumps, each clump's candidate pairs by
// rows (the pairs whose first element is one of its elements). Each pair's
// force, and the torque on its second element's clump, go to the pair's own
// slot for the column sums; the torque on the first element's clump is summed
// in registers with the clump's other rows and written once per clump (no
// atomics, no locks), for any contact model. Models with a lane law run in
// batches (kernels/pair_force_batch.hpp), with the same bits, except on the
// steps that also want the element sums.
#pragma once

#include "engine/contact_store.hpp"
#include "engine/parallel.hpp"
#include "kernels/body_view.hpp"
#include "kernels/pair_force_batch.hpp"
#include "kernels/pair_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace regolith {

/// Where the pair pass leaves each clump's row sums: the force and the torque
/// about the clump's centre of the pairs in its rows, summed in list order from
/// +0, where the clump sums (kernels/reduction.hpp) go on with its columns.
/// Likewise per element for its own rows, unless element_force is empty.
/// Pairs apart add nothing: their slots are zeros, and a sum that starts at +0
/// never holds -0, so adding a zero would not change it.
struct RowSums {
  ClumpRanges clumps;
  std::span<Vec3> clump_force;
  std::span<Vec3> clump_torque;
  std::span<Vec3> element_force;
  std::span<Vec3> element_torque;
};

/// What a pair adds to its first element's row sums.
enum class RowTerm { none, force, force_and_torque };

/// The rows of clumps [begin, end), with the element sums too if kElementSums.
/// Flattened: the contact model and Eigen's small vector operations are
/// inlined into the loop (GCC otherwise keeps the model out of line).
template <class Model, bool kElementSums>
[[gnu::flatten]] void pair_force_range(std::size_t begin, std::size_t end, const BodyView& body,
                                       const typename Model::Params& model_params, double dt, ContactStore& contacts,
                                       const RowSums& sums) {
  const Model model{};
  const typename Model::Params params = model_params;
  constexpr bool kRolling = Model::keeps_rolling_torque;
  // Everything the loop reads or writes through local spans: Eigen's packet
  // stores may alias anything to GCC, which otherwise reloads every array's
  // address from `body` and `contacts` after each store.
  const BodyView view = body;
  const HistoryColumns history{contacts.tangential_spring, contacts.rolling_torque};
  const std::span<const ElementId> first(contacts.first), second(contacts.second);
  const std::span<const ContactId> row_start(contacts.row_start);
  const std::span<const ImageShift> image_shift(contacts.image_shift);
  const Vec3 period = contacts.period;
  const std::span<Vec3> force_on_first(contacts.force_on_first), torque_on_second(contacts.torque_on_second);
  const std::span<std::uint8_t> live(contacts.slots_live);
  const RowSums out = sums;
  // Pair p of first element i: its slots written, and its force and torque on
  // i's clump in `force` and `torque` where the result says so.
  const auto evaluate = [&](std::size_t p, ElementId i, Vec3& force, Vec3& torque) {
    const ElementId j = second[p];
    const auto [xi, d, ri, rj, touch, dist2] = pair_reach(view, i, j, image_shift[p], period);
    if (dist2 >= touch * touch) {
      // Apart: the contact is over and its tangential spring released. Slots
      // already zero are left alone (a model with a neck may pull apart pairs,
      // and writes them all).
      if (!ActsApart<Model> && !live[p]) return RowTerm::none;
      live[p] = ActsApart<Model> ? 1 : 0;
      history.store<kRolling>(p, ContactHistory{});
      force_on_first[p].setZero();
      torque_on_second[p].setZero();
      if constexpr (ActsApart<Model>) {
        // A pull along the line of centres has no moment about either centre.
        // Pairs out of reach (all of them without a neck) cost one square root.
        const double dist = std::sqrt(dist2);
        const ContactGeometry g{d / dist, 0.0, ri * rj / touch};
        if (dist - touch < model.apart_reach(g, params)) {
          const Vec3 vi = view.point_velocity(i, view.element_arm(i));
          const Vec3 vj = view.point_velocity(j, view.element_arm(j));
          force = model.apart(dist - touch, g, PairKinematics{vj - vi}, params);
          force_on_first[p] = force;
          return RowTerm::force;
        }
      }
      return RowTerm::none;
    }
    live[p] = 1;
    const double dist = std::sqrt(dist2);
    const ContactGeometry g{d * (1.0 / dist), touch - dist, ri * rj / touch};
    // Contact point halfway through the overlap.
    const double arm_i = ri - 0.5 * g.overlap;
    const double arm_j = rj - 0.5 * g.overlap;
    // From each clump's centre of mass to the contact point.
    const Vec3 lever_i = view.element_arm(i) + arm_i * g.normal;
    const Vec3 lever_j = view.element_arm(j) - arm_j * g.normal;
    const Vec3 vi = view.point_velocity(i, lever_i);
    const Vec3 vj = view.point_velocity(j, lever_j);
    const Vec3 wi = view.clump_angular_velocity[view.element_owner[i]];
    const Vec3 wj = view.clump_angular_velocity[view.element_owner[j]];
    ContactHistory h = history.load<kRolling>(p);
    const ContactForce f = model(g, PairKinematics{vj - vi, wj - wi}, params, dt, h);
    history.store<kRolling>(p, h);
    // Torques about the clumps' centres, so a clump's rows and columns add
    // as they come. j feels -F at lever_j: lever_j x (-F) = F x lever_j.
    force_on_first[p] = f.force_on_i;
    torque_on_second[p] = f.force_on_i.cross(lever_j) - f.couple_on_i;
    force = f.force_on_i;
    torque = lever_i.cross(f.force_on_i) + f.couple_on_i;
    return RowTerm::force_and_torque;
  };
  const auto add = [](RowTerm term, const Vec3& force, const Vec3& torque, Vec3& f, Vec3& t) {
    if (term == RowTerm::none) return;
    f += force;
    if (term == RowTerm::force_and_torque) t += torque;
  };
  for (std::size_t c = begin; c < end; ++c) {
    Vec3 clump_force = Vec3::Zero();
    Vec3 clump_torque = Vec3::Zero();
    const ElementId first_element = out.clumps.first_element[c];
    const ElementId last_element = first_element + out.clumps.element_count[c];
    Vec3 force, torque;
    if constexpr (kElementSums) {
      for (ElementId i = first_element; i < last_element; ++i) {
        Vec3 element_force = Vec3::Zero();
        Vec3 element_torque = Vec3::Zero();
        for (ContactId p = row_start[i]; p < row_start[i + 1]; ++p) {
          prefetch_second_ahead(view, second, p);
          const RowTerm term = evaluate(p, i, force, torque);
          add(term, force, torque, clump_force, clump_torque);
          add(term, force, torque, element_force, element_torque);
        }
        out.element_force[i] = element_force;
        out.element_torque[i] = element_torque;
      }
    } else {
      // One loop over the clump's rows, not one per element: rows are short,
      // and each loop's exit is a branch the predictor misses.
      const ContactId rows_end = row_start[last_element];
      for (ContactId p = row_start[first_element]; p < rows_end; ++p) {
        prefetch_second_ahead(view, second, p);
        add(evaluate(p, first[p], force, torque), force, torque, clump_force, clump_torque);
      }
    }
    out.clump_force[c] = clump_force;
    out.clump_torque[c] = clump_torque;
  }
}

/// Every pair of `contacts`, by the rows of the clumps of `sums.clumps`, which
/// must cover the elements in order.
template <class Model>
void pair_force_pass(const Executor& exec, const BodyView& body, const typename Model::Params& params, double dt,
                     ContactStore& contacts, const RowSums& sums) {
  if (Model::keeps_rolling_torque && !contacts.keeps_rolling_torque)
    throw std::logic_error("pair pass: the model keeps a rolling torque and the contact list has no column for it");
  const std::size_t clumps = sums.clumps.first_element.size();
  const std::size_t elements = contacts.row_start.empty() ? 0 : contacts.row_start.size() - 1;
  const bool covered =
      clumps == 0 ? elements == 0
                  : sums.clumps.first_element[0] == 0 &&
                        sums.clumps.first_element[clumps - 1] + sums.clumps.element_count[clumps - 1] == elements;
  if (!covered) throw std::logic_error("pair pass: the clump ranges do not cover the contact list's elements");
  if (contacts.slots_live.size() != contacts.size()) contacts.slots_live.assign(contacts.size(), 1);
  // About 4,096 pairs a task, as the pass by pairs had.
  const std::size_t pairs_per_clump = clumps == 0 ? 1 : std::max<std::size_t>(1, contacts.size() / clumps);
  exec.for_range(clumps, std::max<std::size_t>(1, 4096 / pairs_per_clump), [&](std::size_t begin, std::size_t end) {
    if constexpr (BatchedModel<Model>) {
      if (sums.element_force.empty())
        return pair_force_batched_range<Model>(begin, end, body, params, dt, contacts, sums.clumps, sums.clump_force,
                                               sums.clump_torque);
    }
    if (sums.element_force.empty())
      pair_force_range<Model, false>(begin, end, body, params, dt, contacts, sums);
    else
      pair_force_range<Model, true>(begin, end, body, params, dt, contacts, sums);
  });
}

}  // namespace regolith
