// The clump sums (each clump's rows, then its columns, then its elements'
// walls) and the element sums they can write beside them, against a
// brute-force reference that visits every pair and wall slot once in list
// order; bitwise the same for any thread count, and the same clump sums whether
// or not the element sums are written. The rows' sums are the pair pass's
// (RowSums); here the test sums them from its own per-pair torques, as the pair
// pass would, and the reduction goes on from them. The pair slots hold torques
// about the clumps' centres of mass, the wall slots torques about the element
// centres.
#include "kernels/reduction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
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
  std::vector<Vec3> torque_on_first;      // per pair: what the pair pass sums in its rows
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
      s.torque_on_first.push_back(apart ? Vec3::Zero() : random_vector(rng));
      c.torque_on_second.push_back(apart ? Vec3::Zero() : random_vector(rng));
    }
    c.row_start.push_back(static_cast<ContactId>(c.first.size()));
  }
  c.column_start.assign(n + 1, 0);
  for (ElementId j : c.second) ++c.column_start[j + 1];
  for (std::size_t e = 0; e < n; ++e) c.column_start[e + 1] += c.column_start[e];
  c.column_pairs.resize(c.second.size());
  std::vector<ContactId> fill(c.column_start.begin(), c.column_start.end() - 1);
  for (ContactId p = 0; p < c.second.size(); ++p) c.column_pairs[fill[c.second[p]]++] = p;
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

/// Every pair once, in list order, to both its clumps; then every active wall
/// slot. Element torques about the element centre: a pair's torque about the
/// clump's centre less the lever arm's moment of the pair's force.
Sums brute_force(const Specimen& s) {
  const std::size_t n = s.element_position.size();
  const std::size_t clumps = s.first_element.size();
  std::vector<ClumpId> owner(n);
  for (std::size_t c = 0; c < clumps; ++c)
    for (std::uint32_t k = 0; k < s.element_count[c]; ++k) owner[s.first_element[c] + k] = static_cast<ClumpId>(c);
  const auto lever = [&](std::size_t e) -> Vec3 { return s.element_position[e] - s.clump_position[owner[e]]; };
  Sums out{std::vector<Vec3>(n, Vec3::Zero()),
           std::vector<Vec3>(n, Vec3::Zero()),
           std::vector<Vec3>(clumps, Vec3::Zero()),
           std::vector<Vec3>(clumps, Vec3::Zero()),
           {}};
  const ContactStore& c = s.contacts;
  for (std::size_t p = 0; p < c.size(); ++p) {
    const ElementId i = c.first[p];
    const ElementId j = c.second[p];
    const Vec3& f = c.force_on_first[p];
    out.clump_force[owner[i]] += f;
    out.clump_torque[owner[i]] += s.torque_on_first[p];
    out.clump_force[owner[j]] -= f;
    out.clump_torque[owner[j]] += c.torque_on_second[p];
    out.element_force[i] += f;
    out.element_torque[i] += s.torque_on_first[p] - lever(i).cross(f);
    out.element_force[j] -= f;
    out.element_torque[j] += c.torque_on_second[p] + lever(j).cross(f);
  }
  for (std::size_t e = 0; e < n; ++e)
    for (std::uint32_t k = s.wall_start[e]; k < s.wall_start[e + 1]; ++k) {
      if (!s.wall_active[s.wall_of[k]]) continue;
      out.element_force[e] += s.wall_force[k];
      out.element_torque[e] += s.wall_torque[k];
      out.clump_force[owner[e]] += s.wall_force[k];
      out.clump_torque[owner[e]] += lever(e).cross(s.wall_force[k]) + s.wall_torque[k];
    }
  return out;
}

Sums fused_pass(const Specimen& s, int threads, bool element_sums) {
  const Executor exec(threads);
  const std::size_t n = element_sums ? s.element_position.size() : 0;
  Sums out{std::vector<Vec3>(n), std::vector<Vec3>(n), std::vector<Vec3>(s.first_element.size()),
           std::vector<Vec3>(s.first_element.size()), std::vector<std::size_t>(s.first_element.size(), 0)};
  // The rows' sums, per clump and per element, in list order from +0.
  const ContactStore& pairs = s.contacts;
  for (std::size_t k = 0; k < s.first_element.size(); ++k) {
    Vec3 f = Vec3::Zero();
    Vec3 t = Vec3::Zero();
    const ElementId first = s.first_element[k];
    for (ContactId p = pairs.row_start[first]; p < pairs.row_start[first + s.element_count[k]]; ++p) {
      f += pairs.force_on_first[p];
      t += s.torque_on_first[p];
    }
    out.clump_force[k] = f;
    out.clump_torque[k] = t;
  }
  for (std::size_t e = 0; e < n; ++e) {
    out.element_force[e] = Vec3::Zero();
    out.element_torque[e] = Vec3::Zero();
    for (ContactId p = pairs.row_start[e]; p < pairs.row_start[e + 1]; ++p) {
      out.element_force[e] += pairs.force_on_first[p];
      out.element_torque[e] += s.torque_on_first[p];
    }
  }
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

// The slots are of order one and a clump or element sums a few dozen: the two
// orders of summation may differ by some ulps of the largest partial sum.
void expect_close(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_LT((a[k] - b[k]).norm(), 1e-12) << what << " " << k;
}

void expect_sums_of_each_clump(const std::vector<std::uint32_t>& sizes) {
  const Specimen s = make_specimen(sizes, 42 + sizes.size());
  ASSERT_GT(s.contacts.size(), 100u);
  const Sums reference = brute_force(s);
  const Sums one = fused_pass(s, 1, true);
  expect_close(one.clump_force, reference.clump_force, "clump force");
  expect_close(one.clump_torque, reference.clump_torque, "clump torque");
  expect_close(one.element_force, reference.element_force, "element force");
  expect_close(one.element_torque, reference.element_torque, "element torque");
  for (int threads : {1, 2})
    for (bool element_sums : {true, false}) {
      const Sums other = fused_pass(s, threads, element_sums);
      expect_same_bits(other.clump_force, one.clump_force, "clump force");
      expect_same_bits(other.clump_torque, one.clump_torque, "clump torque");
      if (element_sums) {
        expect_same_bits(other.element_force, one.element_force, "element force");
        expect_same_bits(other.element_torque, one.element_torque, "element torque");
      }
      for (std::size_t c = 0; c < sizes.size(); ++c) EXPECT_EQ(other.after_calls[c], 1u) << "clump " << c;
    }
}

TEST(ClumpSums, EqualTheBruteForceSumsForSpheres) { expect_sums_of_each_clump(std::vector<std::uint32_t>(5000, 1)); }

TEST(ClumpSums, EqualTheBruteForceSumsForTenSphereClumps) {
  expect_sums_of_each_clump(std::vector<std::uint32_t>(3000, 10));
}

TEST(ClumpSums, EqualTheBruteForceSumsForMixedClumps) {
  // Clumps of 1 to 53 elements side by side: runs of rows and columns of many lengths.
  std::vector<std::uint32_t> sizes;
  for (int k = 0; k < 400; ++k)
    for (std::uint32_t size : {1u, 15u, 16u, 17u, 53u, 2u}) sizes.push_back(size);
  expect_sums_of_each_clump(sizes);
}

}  // namespace
}  // namespace regolith::test
