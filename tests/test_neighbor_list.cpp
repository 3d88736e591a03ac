// The cell-list contact detector against a slow O(N^2) reference over all
// periodic images: the same set of (first, second, image_key) candidates with
// a gap below the skin, the same image offsets, pairs inside a clump excluded,
// including a periodic axis thinner than the cut-off where one pair counts
// through several images; and history carried across a rebuild by key.
#include "support.hpp"

#include "kernels/neighbor_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <random>
#include <tuple>
#include <vector>

namespace regolith::test {
namespace {

using Key = std::tuple<ElementId, ElementId, int, int, int>;  // first, second, image key

struct Cloud {
  std::vector<Vec3> position;
  std::vector<double> radius;
  std::vector<ClumpId> owner;
  std::vector<Image> clump_image;  // per owner
  PeriodicBox box;
  double skin = 0.0;
  NeighborInput input() const { return {position, radius, owner, clump_image}; }
};

// Random spheres grouped into clumps of min_members to max_members consecutive
// elements; positions partly outside the box (the detector must wrap them itself).
Cloud make_cloud(std::size_t n, unsigned seed, double y_extent = 1.2e-3, unsigned min_members = 1,
                 unsigned max_members = 3) {
  std::mt19937 gen(seed);
  Cloud c;
  const double r_max = 1.5e-4;
  c.skin = 0.3e-4;
  const double cutoff = 2.0 * r_max + c.skin;
  c.box.periodic = {true, false, true};
  c.box.lo = Vec3(-1.0e-3, 0.0, 2.0e-3);
  c.box.hi = Vec3(2.0e-3, 0.0, 2.0e-3 + 0.7 * cutoff);  // z thinner than the cut-off
  const double lx = c.box.length(0);
  const double lz = c.box.length(2);
  ClumpId owner = 0;
  while (c.position.size() < n) {
    const std::size_t members = min_members + gen() % (max_members - min_members + 1);
    Image img = Image::Zero();
    img.x() = static_cast<std::int32_t>(gen() % 5) - 2;
    img.z() = static_cast<std::int32_t>(gen() % 5) - 2;
    c.clump_image.push_back(img);
    const Vec3 centre(uniform(gen, c.box.lo.x() - 0.2 * lx, c.box.hi.x() + 0.2 * lx), uniform(gen, 0.0, y_extent),
                      uniform(gen, c.box.lo.z() - lz, c.box.hi.z() + lz));
    for (std::size_t k = 0; k < members && c.position.size() < n; ++k) {
      c.position.push_back(centre +
                           Vec3(uniform(gen, -1e-4, 1e-4), uniform(gen, -1e-4, 1e-4), uniform(gen, -1e-4, 1e-4)));
      c.radius.push_back(uniform(gen, 0.5e-4, r_max));
      c.owner.push_back(owner);
    }
    ++owner;
  }
  return c;
}

struct Expected {
  Vec3 offset;
};

// Every pair of elements of different clumps, every image within reach.
std::map<Key, Expected> brute_force(const Cloud& c) {
  std::map<Key, Expected> out;
  const int kx = 3, kz = 8;
  for (ElementId i = 0; i < c.position.size(); ++i)
    for (ElementId j = i + 1; j < c.position.size(); ++j) {
      if (c.owner[i] == c.owner[j]) continue;
      const double reach = c.radius[i] + c.radius[j] + c.skin;
      for (int sx = -kx; sx <= kx; ++sx)
        for (int sz = -kz; sz <= kz; ++sz) {
          const Vec3 offset(sx * c.box.length(0), 0.0, sz * c.box.length(2));
          if ((c.position[j] + offset - c.position[i]).squaredNorm() >= reach * reach) continue;
          const Image key = Image(sx, 0, sz) - c.clump_image[c.owner[j]] + c.clump_image[c.owner[i]];
          out[{i, j, key.x(), key.y(), key.z()}] = {offset};
        }
    }
  return out;
}

// The list keeps no key: it follows from the shift and the image counts the
// list was built with (those of `c` when this is called).
Key key_of(const Cloud& c, const ContactStore& s, std::size_t p) {
  const Image k = image_key(s.image_shift[p], c.clump_image[c.owner[s.first[p]]], c.clump_image[c.owner[s.second[p]]]);
  return {s.first[p], s.second[p], k.x(), k.y(), k.z()};
}

void expect_well_formed(const Cloud& c, const ContactStore& s) {
  const std::size_t n = c.position.size();
  ASSERT_EQ(s.row_start.size(), n + 1);
  ASSERT_EQ(s.column_start.size(), n + 1);
  for (std::size_t e = 0; e < n; ++e)
    for (ContactId p = s.row_start[e]; p < s.row_start[e + 1]; ++p) {
      ASSERT_EQ(s.first[p], e);
      ASSERT_LT(s.first[p], s.second[p]);
      if (p > s.row_start[e]) {
        ASSERT_LT(key_of(c, s, p - 1), key_of(c, s, p)) << "row not sorted by (second, key)";
      }
    }
  std::vector<int> seen(s.size(), 0);
  for (std::size_t e = 0; e < n; ++e)
    for (ContactId k = s.column_start[e]; k < s.column_start[e + 1]; ++k) {
      ASSERT_EQ(s.second[s.column_pairs[k]], e);
      ++seen[s.column_pairs[k]];
    }
  for (int v : seen) ASSERT_EQ(v, 1);
}

// The list of `c` against the reference; returns the grid it was built with.
CellGrid expect_matches_brute_force(const Cloud& c) {
  const Executor exec(1);
  CellGrid grid;
  PairHistory previous;
  ContactStore fresh;
  build_contact_list(exec, c.input(), c.box, c.skin, grid, previous, fresh);
  expect_well_formed(c, fresh);

  const std::map<Key, Expected> want = brute_force(c);
  std::map<Key, std::size_t> got;
  for (std::size_t p = 0; p < fresh.size(); ++p) {
    EXPECT_TRUE(got.emplace(key_of(c, fresh, p), p).second) << "duplicate candidate";
  }
  std::size_t missing = 0, extra = 0;
  for (const auto& [k, e] : want) {
    const auto it = got.find(k);
    if (it == got.end()) {
      ++missing;
      continue;
    }
    EXPECT_LT((fresh.image_offset(it->second) - e.offset).norm(), 1e-15);
  }
  for (const auto& [k, p] : got) extra += want.count(k) == 0;
  EXPECT_EQ(missing, 0u);
  EXPECT_EQ(extra, 0u);
  EXPECT_EQ(fresh.size(), want.size());

  // The set-up must exercise what it claims: pairs through several images of the thin axis.
  std::map<std::pair<ElementId, ElementId>, int> images;
  for (const auto& [k, e] : want) ++images[{std::get<0>(k), std::get<1>(k)}];
  int most = 0;
  for (const auto& [pair, count] : images) most = std::max(most, count);
  std::printf("%zu candidates over %zu pairs; up to %d images of one pair\n", want.size(), images.size(), most);
  EXPECT_GE(most, 3);
  EXPECT_GT(want.size(), 500u);
  return grid;
}

TEST(NeighborList, MatchesBruteForceOverAllPeriodicImages) {
  // Clumps of 1-3 elements.
  expect_matches_brute_force(make_cloud(400, 7));
}

TEST(NeighborList, ElementSearchOfLoneSpheresMatchesBruteForce) {
  const CellGrid grid = expect_matches_brute_force(make_cloud(400, 8, 1.2e-3, 1, 1));
  EXPECT_TRUE(grid.clump_id.empty()) << "one element per clump: the search over element cells";
}

TEST(NeighborList, ClumpSearchMatchesBruteForce) {
  // Clumps of 4-10 elements: searched by their bounding spheres first.
  const CellGrid grid = expect_matches_brute_force(make_cloud(600, 9, 1.2e-3, 4, 10));
  EXPECT_FALSE(grid.clump_id.empty()) << "clumps of several elements: the search over clump cells";
  EXPECT_FALSE(grid.near.empty());
}

TEST(NeighborList, ClumpSearchWithAFewFastClumpsMatchesBruteForce) {
  // Three clumps whose elements reach far (the margins of fast clumps) are
  // left out of the clump cells, which stay sized for the rest, and are searched
  // against every clump and image instead.
  Cloud c = make_cloud(600, 12, 1.2e-3, 4, 10);
  for (std::size_t e = 0; e < c.position.size(); ++e)
    if (c.owner[e] == 3 || c.owner[e] == 4 || c.owner[e] == 40) c.radius[e] += 4.0e-4;
  const CellGrid grid = expect_matches_brute_force(c);
  ASSERT_FALSE(grid.clump_id.empty());
  EXPECT_EQ(grid.clump_bins.sorted.size() + 3, grid.clump_id.size()) << "the three should be out of the cells";
}

TEST(NeighborList, ClumpsWithScatteredElementIdsFallBackToElementSearch) {
  Cloud c = make_cloud(600, 10, 1.2e-3, 4, 10);
  // Reverse every other pair of neighbouring ids: the clumps' elements are no
  // longer contiguous.
  for (std::size_t e = 0; e + 1 < c.position.size(); e += 4) {
    std::swap(c.position[e], c.position[e + 1]);
    std::swap(c.radius[e], c.radius[e + 1]);
    std::swap(c.owner[e], c.owner[e + 1]);
  }
  bool scattered = false;
  for (std::size_t e = 2; e < c.owner.size(); ++e)
    scattered |= c.owner[e] == c.owner[e - 2] && c.owner[e - 1] != c.owner[e];
  ASSERT_TRUE(scattered);
  const CellGrid grid = expect_matches_brute_force(c);
  EXPECT_TRUE(grid.near.empty());
}

TEST(NeighborList, ClumpsOutOfIdOrderFallBackToElementSearch) {
  // Contiguous clumps numbered from the last to the first: the clump search
  // keeps only clumps of higher id as neighbours, which is right only where
  // higher ids hold higher element ids.
  Cloud c = make_cloud(600, 13, 1.2e-3, 4, 10);
  const ClumpId last = c.owner.back();
  for (ClumpId& o : c.owner) o = last - o;
  std::reverse(c.clump_image.begin(), c.clump_image.end());
  const CellGrid grid = expect_matches_brute_force(c);
  EXPECT_TRUE(grid.near.empty());
}

TEST(NeighborList, HistoryFollowsKeysAcrossRebuildAndWrap) {
  Cloud c = make_cloud(400, 11);
  const Executor exec(1);
  CellGrid grid;
  PairHistory empty, history;
  ContactStore first, second;
  build_contact_list(exec, c.input(), c.box, c.skin, grid, empty, first);
  std::map<Key, Vec3> tagged;
  for (std::size_t p = 0; p < first.size(); ++p) {
    first.tangential_spring[p] = Vec3(static_cast<double>(p) + 1.0, first.first[p], first.second[p]);
    tagged[key_of(c, first, p)] = first.tangential_spring[p];
  }
  // The history is taken with the image counts the list was built with.
  keep_pairs_with_history(exec, first, c.owner, c.clump_image, history);
  // Small motion, then wrap some clumps by one period along x and z (positions
  // and image counts change together, the unwrapped geometry does not).
  std::mt19937 gen(5);
  for (Vec3& x : c.position)
    x += Vec3(uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0)) * 0.2 * c.skin;
  for (ClumpId o = 0; o < c.clump_image.size(); o += 3) {
    for (std::size_t e = 0; e < c.position.size(); ++e)
      if (c.owner[e] == o) c.position[e] -= Vec3(c.box.length(0), 0.0, c.box.length(2));
    c.clump_image[o] += Image(1, 0, 1);
  }
  build_contact_list(exec, c.input(), c.box, c.skin, grid, history, second);
  expect_well_formed(c, second);
  std::size_t carried = 0, fresh_pairs = 0;
  for (std::size_t p = 0; p < second.size(); ++p) {
    const auto it = tagged.find(key_of(c, second, p));
    if (it != tagged.end()) {
      EXPECT_EQ(second.tangential_spring[p], it->second);
      ++carried;
    } else {
      EXPECT_EQ(second.tangential_spring[p], Vec3::Zero());
      ++fresh_pairs;
    }
  }
  std::printf("%zu histories carried, %zu new pairs\n", carried, fresh_pairs);
  EXPECT_GT(carried, 0.8 * static_cast<double>(first.size()));
  // The list after the rebuild still matches the reference.
  EXPECT_EQ(second.size(), brute_force(c).size());
}

// The rebuild merges history from a copy of only the pairs that carry one
// (keep_pairs_with_history): each pair of the new list must get the spring of
// the old pair with its key if that one carried a spring, and zero otherwise,
// at 1 and 2 threads.
TEST(NeighborList, HistoryFromThePairsWithHistoryGoesToThePairsOfTheSameKey) {
  Cloud c = make_cloud(5000, 13);  // two chunks of rows
  CellGrid grid;
  PairHistory empty;
  ContactStore first;
  build_contact_list(Executor(1), c.input(), c.box, c.skin, grid, empty, first);
  // Every third pair carries a spring; the others none.
  std::size_t with_history = 0;
  std::map<Key, Vec3> tagged;
  for (std::size_t p = 0; p < first.size(); ++p)
    if (p % 3 == 0) {
      first.tangential_spring[p] = Vec3(static_cast<double>(p) + 1.0, -2.0, 0.5);
      tagged[key_of(c, first, p)] = first.tangential_spring[p];
      ++with_history;
    }
  std::mt19937 gen(8);
  for (Vec3& x : c.position)
    x += Vec3(uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0)) * 0.2 * c.skin;
  for (int threads : {1, 2}) {
    const Executor exec(threads);
    PairHistory history;
    ContactStore rebuilt;
    keep_pairs_with_history(exec, first, c.owner, c.clump_image, history);
    EXPECT_EQ(history.size(), with_history);
    EXPECT_EQ(history.row_start.size(), first.row_start.size());
    for (std::size_t p = 0, k = 0; p < first.size(); ++p)
      if (p % 3 == 0) {
        ASSERT_EQ(history.tangential_spring[k], first.tangential_spring[p]);
        ASSERT_EQ(history.second[k], first.second[p]);
        const Key key = key_of(c, first, p);
        ASSERT_EQ(history.image_key[k], Image(std::get<2>(key), std::get<3>(key), std::get<4>(key)));
        ++k;
      }
    build_contact_list(exec, c.input(), c.box, c.skin, grid, history, rebuilt);
    std::size_t carried = 0;
    for (std::size_t p = 0; p < rebuilt.size(); ++p) {
      const auto it = tagged.find(key_of(c, rebuilt, p));
      const Vec3 want = it == tagged.end() ? Vec3(Vec3::Zero()) : it->second;
      ASSERT_EQ(rebuilt.tangential_spring[p], want) << "pair " << p;
      carried += it == tagged.end() ? 0 : 1;
    }
    EXPECT_GT(carried, with_history / 2);
  }
}

void expect_same_list_for_one_and_two_threads(const Cloud& c) {
  CellGrid g1, g2;
  PairHistory empty;
  ContactStore one, two;
  build_contact_list(Executor(1), c.input(), c.box, c.skin, g1, empty, one);
  build_contact_list(Executor(2), c.input(), c.box, c.skin, g2, empty, two);
  ASSERT_EQ(one.size(), two.size());
  EXPECT_EQ(one.first, two.first);
  EXPECT_EQ(one.second, two.second);
  EXPECT_EQ(one.row_start, two.row_start);
  EXPECT_EQ(one.column_pairs, two.column_pairs);
  for (std::size_t p = 0; p < one.size(); ++p) {
    ASSERT_EQ(one.image_shift[p], two.image_shift[p]);
  }
}

TEST(NeighborList, ListIsIdenticalForAnyThreadCount) {
  // > 2048 elements: several chunks; lone spheres and small clumps, then clumps of 4-10.
  expect_same_list_for_one_and_two_threads(make_cloud(5000, 3, 15e-3, 1, 1));
  expect_same_list_for_one_and_two_threads(make_cloud(5000, 3, 15e-3));
  expect_same_list_for_one_and_two_threads(make_cloud(5000, 3, 15e-3, 4, 10));
}

}  // namespace
}  // namespace regolith::test
