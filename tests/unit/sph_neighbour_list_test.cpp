// Verlet half lists (neighbour_list.hpp) against a brute-force all-pairs search: the same pairs,
// each exactly once, under the row the header promises; the rebuild criterion, and that a list
// which does not need a rebuild still holds every pair in range after the particles have moved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "hvi/sph/neighbour_list.hpp"

namespace {

using hvi::sph::NeighbourList;
using Pair = std::pair<int, int>;  // (listing row, neighbour)

struct Cloud {
  std::vector<double> x, h;
};

// Random points in [-0.5, 0.5]^3 (cells on both sides of the origin) with h in [0.04, 0.1].
Cloud random_cloud(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> pos(-0.5, 0.5), len(0.04, 0.1);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) c.x.push_back(pos(gen));
    c.h.push_back(len(gen));
  }
  return c;
}

double distance(const Cloud& c, int a, int b) {
  return std::hypot(c.x[3 * a] - c.x[3 * b], c.x[3 * a + 1] - c.x[3 * b + 1], c.x[3 * a + 2] - c.x[3 * b + 2]);
}

// Every pair within support (h_a + h_b)/2 + skin with an owned member, listed under the member with
// the lower key (the row itself when key is empty); ghost-ghost pairs are not listed.
std::multiset<Pair> brute_force_pairs(const Cloud& c, std::size_t n_owned, double support, double skin,
                                      const std::vector<std::uint64_t>& key = {}) {
  const int n = static_cast<int>(c.h.size());
  const auto key_of = [&](int row) { return key.empty() ? std::uint64_t(row) : key[row]; };
  std::multiset<Pair> pairs;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      if (distance(c, a, b) >= support * 0.5 * (c.h[a] + c.h[b]) + skin) continue;
      if (a >= static_cast<int>(n_owned) && b >= static_cast<int>(n_owned)) continue;
      if (key_of(a) < key_of(b)) pairs.insert({a, b});
      else pairs.insert({b, a});
    }
  return pairs;
}

std::multiset<Pair> listed_pairs(const NeighbourList& list) {
  std::multiset<Pair> pairs;
  for (std::size_t a = 0; a + 1 < list.offsets.size(); ++a)
    for (std::int32_t k = list.offsets[a]; k < list.offsets[a + 1]; ++k) pairs.insert({int(a), list.neighbours[k]});
  return pairs;
}

void expect_matches_brute_force(const Cloud& cloud, std::size_t n_owned, double support, double skin,
                                const std::vector<std::uint64_t>& key = {}) {
  NeighbourList list;
  hvi::sph::build_neighbour_list(cloud.x, cloud.h, key, n_owned, support, skin, list);
  const std::size_t n = cloud.h.size();
  const auto key_of = [&](int row) { return key.empty() ? std::uint64_t(row) : key[row]; };
  ASSERT_EQ(list.rows(), n);  // every row has a list, ghosts too
  EXPECT_EQ(list.offsets.front(), 0);
  EXPECT_EQ(static_cast<std::size_t>(list.offsets.back()), list.neighbours.size());
  EXPECT_TRUE(std::is_sorted(list.offsets.begin(), list.offsets.end()));
  EXPECT_EQ(list.support, support);
  EXPECT_EQ(list.skin, skin);
  // The rows are visited in ascending key, each once; each row's neighbours come in ascending key.
  ASSERT_EQ(list.visit.size(), n);
  for (std::size_t i = 1; i < n; ++i) EXPECT_LT(key_of(list.visit[i - 1]), key_of(list.visit[i]));
  for (std::size_t a = 0; a < n; ++a)
    for (std::int32_t k = list.offsets[a] + 1; k < list.offsets[a + 1]; ++k)
      EXPECT_LT(key_of(list.neighbours[k - 1]), key_of(list.neighbours[k])) << "row " << a;
  const std::multiset<Pair> expected = brute_force_pairs(cloud, n_owned, support, skin, key);
  const std::multiset<Pair> got = listed_pairs(list);
  ASSERT_GT(expected.size(), 5 * n_owned);  // the cloud is dense enough for a real test
  EXPECT_EQ(got.size(), list.pair_count());
  EXPECT_EQ(got.size(), expected.size());
  // Each pair exactly once: neither (a, b) twice nor both (a, b) and (b, a).
  for (const Pair& p : got) {
    EXPECT_EQ(got.count(p), 1u) << p.first << " " << p.second;
    EXPECT_NE(p.first, p.second);
    EXPECT_LT(key_of(p.first), key_of(p.second)) << "pair under the higher key";
    EXPECT_TRUE(p.first < static_cast<int>(n_owned) || p.second < static_cast<int>(n_owned)) << "ghost pair";
  }
  std::vector<Pair> missing, extra;
  std::set_difference(expected.begin(), expected.end(), got.begin(), got.end(), std::back_inserter(missing));
  std::set_difference(got.begin(), got.end(), expected.begin(), expected.end(), std::back_inserter(extra));
  EXPECT_TRUE(missing.empty()) << missing.size() << " pairs missing, first " << missing.front().first << " "
                               << missing.front().second;
  EXPECT_TRUE(extra.empty()) << extra.size() << " pairs too many, first " << extra.front().first << " "
                             << extra.front().second;
}

// Distinct keys in random order (global ids of particles that migrated): a permutation of 0..n-1
// spread out to large values.
std::vector<std::uint64_t> shuffled_keys(std::size_t n, unsigned seed) {
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) key[i] = 1000003u * i + 17u;
  std::shuffle(key.begin(), key.end(), std::mt19937(seed));
  return key;
}

TEST(SphNeighbourList, AllOwnedMatchesBruteForce) {
  const Cloud cloud = random_cloud(2000, 1u);
  expect_matches_brute_force(cloud, cloud.h.size(), 2.0, 0.0);
  expect_matches_brute_force(cloud, cloud.h.size(), 2.0, 0.015);
  expect_matches_brute_force(cloud, cloud.h.size(), 3.0, 0.01);  // quintic support
}

TEST(SphNeighbourList, WithGhostRowsMatchesBruteForce) {
  const Cloud cloud = random_cloud(2000, 2u);
  expect_matches_brute_force(cloud, 1400, 2.0, 0.01);
  expect_matches_brute_force(cloud, 1, 2.0, 0.01);
}

// With keys, a pair whose lower key is a ghost's is listed under the ghost row.
TEST(SphNeighbourList, WithKeysListsUnderTheLowerKeyGhostsToo) {
  const Cloud cloud = random_cloud(2000, 5u);
  const std::vector<std::uint64_t> key = shuffled_keys(cloud.h.size(), 6u);
  expect_matches_brute_force(cloud, cloud.h.size(), 2.0, 0.01, key);
  expect_matches_brute_force(cloud, 1400, 2.0, 0.01, key);
  NeighbourList list;
  hvi::sph::build_neighbour_list(cloud.x, cloud.h, key, 1400, 2.0, 0.01, list);
  EXPECT_GT(list.offsets.back() - list.offsets[1400], 100) << "some pairs should be listed under ghost rows";
}

// What the order is for: a pair loop that adds every pair to both members, walking `visit`, gives
// each owned particle a sum with the same bits whichever of its neighbours are owned here. The
// particles of one cloud are split into two "ranks" by a plane; each rank lists its own particles
// and, as ghosts, the other's within reach, in its own row order. The sums of sqrt(d) (a value that
// rounds differently in every order) match the all-owned list's bit for bit.
TEST(SphNeighbourList, PairSumsHaveTheSameBitsOnAnyPartition) {
  const Cloud cloud = random_cloud(3000, 7u);
  const std::vector<std::uint64_t> key = shuffled_keys(cloud.h.size(), 8u);
  const double support = 2.0, skin = 0.01;
  const auto pair_sums = [&](const Cloud& c, const std::vector<std::uint64_t>& k, std::size_t n_owned) {
    NeighbourList list;
    hvi::sph::build_neighbour_list(c.x, c.h, k, n_owned, support, skin, list);
    std::vector<double> sum(c.h.size(), 0.0);
    for (const std::int32_t a : list.visit) {
      double own = 0.0;
      for (std::int32_t j = list.offsets[a]; j < list.offsets[a + 1]; ++j) {
        const int b = list.neighbours[j];
        const double term = std::sqrt(distance(c, a, b)) * (1.0 + 1e-3 * double(k[b] % 7));
        own += term;
        sum[b] += term;
      }
      sum[a] += own;
    }
    return sum;
  };
  const std::vector<double> whole = pair_sums(cloud, key, cloud.h.size());
  for (const double plane : {-0.2, 0.05, 0.3})
    for (const bool left : {true, false}) {
      // This rank's rows: its particles in their cloud order, then the other side's within reach.
      Cloud part;
      std::vector<std::uint64_t> part_key;
      std::vector<int> origin;
      const auto take = [&](int i) {
        for (int c = 0; c < 3; ++c) part.x.push_back(cloud.x[3 * i + c]);
        part.h.push_back(cloud.h[i]);
        part_key.push_back(key[i]);
        origin.push_back(i);
      };
      const int n = static_cast<int>(cloud.h.size());
      for (int i = n - 1; i >= 0; --i)  // reversed: a row order unlike the whole cloud's
        if ((cloud.x[3 * i] < plane) == left) take(i);
      const std::size_t n_owned = origin.size();
      for (int i = 0; i < n; ++i)
        if ((cloud.x[3 * i] < plane) != left && std::abs(cloud.x[3 * i] - plane) < 0.25) take(i);
      const std::vector<double> part_sum = pair_sums(part, part_key, n_owned);
      for (std::size_t r = 0; r < n_owned; ++r)
        ASSERT_EQ(part_sum[r], whole[origin[r]]) << "particle " << origin[r] << ", plane " << plane;
    }
}

TEST(SphNeighbourList, NoOwnedRowsListsNothing) {
  const Cloud cloud = random_cloud(50, 3u);
  NeighbourList list;
  list.neighbours = {1, 2, 3};
  hvi::sph::build_neighbour_list(cloud.x, cloud.h, {}, 0, 2.0, 0.01, list);
  EXPECT_EQ(list.offsets, std::vector<std::int32_t>(cloud.h.size() + 1, 0));
  EXPECT_EQ(list.pair_count(), 0u);
}

// Rebuild when 2 max_displacement + support max_h_growth reaches the skin (here 0.1, support 2).
TEST(SphNeighbourList, NeedsRebuildFormula) {
  NeighbourList list;
  list.support = 2.0;
  list.skin = 0.1;
  EXPECT_FALSE(hvi::sph::needs_rebuild(list, 0.0, 0.0));
  EXPECT_FALSE(hvi::sph::needs_rebuild(list, 0.049, 0.0));
  EXPECT_TRUE(hvi::sph::needs_rebuild(list, 0.051, 0.0));   // two particles approaching by 0.051 each
  EXPECT_TRUE(hvi::sph::needs_rebuild(list, 0.05, 0.0));    // exactly the skin: rebuild
  EXPECT_FALSE(hvi::sph::needs_rebuild(list, 0.0, 0.049));
  EXPECT_TRUE(hvi::sph::needs_rebuild(list, 0.0, 0.051));   // reach grows by support * growth
  EXPECT_FALSE(hvi::sph::needs_rebuild(list, 0.02, 0.02));  // 0.04 + 0.04 < 0.1
  EXPECT_TRUE(hvi::sph::needs_rebuild(list, 0.02, 0.031));  // 0.04 + 0.062 > 0.1
  list.support = 3.0;
  EXPECT_TRUE(hvi::sph::needs_rebuild(list, 0.0, 0.034));   // 0.102
  EXPECT_FALSE(hvi::sph::needs_rebuild(list, 0.0, 0.033));  // 0.099
}

// What the criterion is for: after moves and growth that do not call for a rebuild, every pair now
// within support (h_a + h_b)/2 is still in the list built before.
TEST(SphNeighbourList, ListStaysCompleteUntilRebuildIsNeeded) {
  Cloud cloud = random_cloud(1500, 4u);
  const double support = 2.0, skin = 0.02;
  NeighbourList list;
  hvi::sph::build_neighbour_list(cloud.x, cloud.h, {}, cloud.h.size(), support, skin, list);
  const std::multiset<Pair> listed = listed_pairs(list);

  std::mt19937 gen(9u);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double max_move = 0.0089, max_growth = 0.00049;  // 2 * 0.0089 + 2 * 0.00049 = 0.01878 < skin
  double moved = 0.0, grown = 0.0;
  for (std::size_t i = 0; i < cloud.h.size(); ++i) {
    double d[3] = {normal(gen), normal(gen), normal(gen)};
    const double len = std::hypot(d[0], d[1], d[2]);
    const double step = max_move * (0.9 + 0.1 * unit(gen));
    for (int k = 0; k < 3; ++k) cloud.x[3 * i + k] += step * d[k] / len;
    const double growth = max_growth * unit(gen);
    cloud.h[i] += growth;
    moved = std::max(moved, step);
    grown = std::max(grown, growth);
  }
  ASSERT_FALSE(hvi::sph::needs_rebuild(list, moved, grown));
  const std::multiset<Pair> now = brute_force_pairs(cloud, cloud.h.size(), support, 0.0);
  ASSERT_GT(now.size(), 1000u);
  for (const Pair& p : now) EXPECT_EQ(listed.count(p), 1u) << p.first << " " << p.second;
}

}  // namespace
