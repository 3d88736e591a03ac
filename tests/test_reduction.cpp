// The fused sums (pair slots and walls to elements, elements to clumps, in one
// pass over clumps, elements taken in blocks) against the two separate passes
// they replace, which sum each element's row, column and walls in turn: bitwise
// the same element and clump forces and torques, for clumps of one element, of
// several, of more than a block, and for any thread count.
#include "kernels/reduction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <random>
#include <vector>

namespace regolith::test {
namespace {

struct Specimen {
  std::vector<ElementId> first_element;
  std::vector<std::uint32_t> element_count;
  std::vector<Vec3> element_position;
  std::vector<Vec3> clump_position;
  ContactStore contacts;
  std::vector<std::uint32_t> wall_start;  // element e's wall slots: [wall_start[e], wall_start[e+1])
  std::vector<std::uint32_t> wall_of;
  std::vector<Vec3> wall_force;
  std::vector<Vec3> wall_torque;
  std::vector<std::uint8_t> wall_active;

  WallForces walls() const { return {wall_start, wall_of, wall_force, wall_torque, wall_active}; }
};

Vec3 random_vector(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return {u(rng), u(rng), u(rng)};
}

/// Clumps of the given sizes; each element paired with up to 7 random later
/// elements (rows sorted, as the neighbour list keeps them), with random slots,
/// a third of them zero as for pairs apart; two walls, the second inactive.
Specimen make_specimen(const std::vector<std::uint32_t>& sizes, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Specimen s;
  ElementId next = 0;
  for (std::uint32_t size : sizes) {
    s.first_element.push_back(next);
    s.element_count.push_back(size);
    s.clump_position.push_back(random_vector(rng));
    for (std::uint32_t k = 0; k < size; ++k) s.element_position.push_back(random_vector(rng));
    next += size;
  }
  const std::size_t n = next;
  ContactStore& c = s.contacts;
  c.row_start.push_back(0);
  for (ElementId i = 0; i < n; ++i) {
    std::vector<ElementId> partners;
    std::uniform_int_distribution<int> how_many(0, 7);
    for (int k = how_many(rng); k > 0 && i + 1 < n; --k)
      partners.push_back(std::uniform_int_distribution<ElementId>(i + 1, static_cast<ElementId>(n - 1))(rng));
    std::sort(partners.begin(), partners.end());
    for (ElementId j : partners) {
      c.first.push_back(i);
      c.second.push_back(j);
      const bool apart = std::uniform_int_distribution<int>(0, 2)(rng) == 0;
      c.force_on_first.push_back(apart ? Vec3::Zero() : random_vector(rng));
      c.torque_on_first.push_back(apart ? Vec3::Zero() : random_vector(rng));
      c.torque_on_second.push_back(apart ? Vec3::Zero() : random_vector(rng));
    }
    c.row_start.push_back(static_cast<ContactId>(c.first.size()));
  }
  c.column_start.assign(n + 1, 0);
  for (ElementId j : c.second) ++c.column_start[j + 1];
  for (std::size_t e = 0; e < n; ++e) c.column_start[e + 1] += c.column_start[e];
  c.column_pairs.resize(c.second.size());
  c.column_element.resize(c.second.size());
  std::vector<ContactId> fill(c.column_start.begin(), c.column_start.end() - 1);
  for (ContactId p = 0; p < c.second.size(); ++p) {
    c.column_element[fill[c.second[p]]] = c.second[p];
    c.column_pairs[fill[c.second[p]]++] = p;
  }
  // Slots for a random subset of the two walls, in wall order, as the slot list keeps them.
  s.wall_start.push_back(0);
  for (std::size_t e = 0; e < n; ++e) {
    for (std::uint32_t w = 0; w < 2; ++w)
      if (std::uniform_int_distribution<int>(0, 1)(rng) == 1) {
        s.wall_of.push_back(w);
        s.wall_force.push_back(random_vector(rng));
        s.wall_torque.push_back(random_vector(rng));
      }
    s.wall_start.push_back(static_cast<std::uint32_t>(s.wall_of.size()));
  }
  s.wall_active = {1, 0};
  return s;
}

struct Sums {
  std::vector<Vec3> element_force, element_torque, clump_force, clump_torque;
  std::vector<std::size_t> after_calls;
};

Sums separate_passes(const Specimen& s) {
  const Executor exec(1);
  const std::size_t n = s.element_position.size();
  Sums out{std::vector<Vec3>(n),
           std::vector<Vec3>(n),
           std::vector<Vec3>(s.first_element.size()),
           std::vector<Vec3>(s.first_element.size()),
           {}};
  reduce_to_elements(exec, s.contacts, s.walls(), out.element_force, out.element_torque);
  reduce_to_clumps(exec, s.element_position, out.element_force, out.element_torque, s.clump_position,
                   ClumpRanges{s.first_element, s.element_count}, out.clump_force, out.clump_torque);
  return out;
}

Sums fused_pass(const Specimen& s, int threads) {
  const Executor exec(threads);
  const std::size_t n = s.element_position.size();
  Sums out{std::vector<Vec3>(n), std::vector<Vec3>(n), std::vector<Vec3>(s.first_element.size()),
           std::vector<Vec3>(s.first_element.size()), std::vector<std::size_t>(s.first_element.size(), 0)};
  std::vector<Vec3> seen_force(s.first_element.size());
  reduce_to_clumps_fused(exec, s.contacts, s.walls(), s.element_position, s.clump_position,
                         ClumpRanges{s.first_element, s.element_count}, out.element_force, out.element_torque,
                         out.clump_force, out.clump_torque, [&](std::size_t c) {
                           // after(c) runs once, with the clump's sums already in place.
                           ++out.after_calls[c];
                           seen_force[c] = out.clump_force[c];
                         });
  for (std::size_t c = 0; c < seen_force.size(); ++c) EXPECT_EQ(seen_force[c], out.clump_force[c]) << "clump " << c;
  return out;
}

void expect_same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (int d = 0; d < 3; ++d)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a[k][d]), std::bit_cast<std::uint64_t>(b[k][d]))
          << what << " " << k << " component " << d;
}

void expect_fused_matches_separate(const std::vector<std::uint32_t>& sizes) {
  const Specimen s = make_specimen(sizes, 42 + sizes.size());
  ASSERT_GT(s.contacts.size(), 100u);
  const Sums reference = separate_passes(s);
  for (int threads : {1, 2}) {
    const Sums fused = fused_pass(s, threads);
    expect_same_bits(fused.element_force, reference.element_force, "element force");
    expect_same_bits(fused.element_torque, reference.element_torque, "element torque");
    expect_same_bits(fused.clump_force, reference.clump_force, "clump force");
    expect_same_bits(fused.clump_torque, reference.clump_torque, "clump torque");
    for (std::size_t c = 0; c < sizes.size(); ++c) EXPECT_EQ(fused.after_calls[c], 1u) << "clump " << c;
  }
}

TEST(FusedSums, MatchTheSeparatePassesForSpheres) {
  expect_fused_matches_separate(std::vector<std::uint32_t>(5000, 1));
}

TEST(FusedSums, MatchTheSeparatePassesForTenSphereClumps) {
  expect_fused_matches_separate(std::vector<std::uint32_t>(3000, 10));
}

TEST(FusedSums, MatchTheSeparatePassesForMixedClumpsLargerThanABlock) {
  // Sizes around and beyond the block of kSumBlock elements, mixed with spheres.
  std::vector<std::uint32_t> sizes;
  for (int k = 0; k < 400; ++k)
    for (std::uint32_t size : {1u, kSumBlock - 1, kSumBlock, kSumBlock + 1, 3 * kSumBlock + 5, 2u})
      sizes.push_back(size);
  expect_fused_matches_separate(sizes);
}

}  // namespace
}  // namespace regolith::test
