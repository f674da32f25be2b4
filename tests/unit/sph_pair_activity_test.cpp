// Failure in SPH (thesis 3.3.5): a failed particle's pairs act through its (compression-only) stress
// alone; a particle removed in vacuum, and in the total-Lagrangian form any failed particle, leaves
// the interactions; with the truncated-cone visibility criterion (Fig. 3.9) pairs of intact particles
// that look past a failed one are cut.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "hvi/sph/neighbour_list.hpp"
#include "hvi/sph/pair_activity.hpp"

namespace {

using hvi::sph::kPairCut;
using hvi::sph::kPairFull;
using hvi::sph::kPairSideA;
using hvi::sph::kPairSideB;
using hvi::sph::NeighbourList;

struct Cloud {
  std::vector<double> x, h, spacing;
  std::vector<std::uint8_t> failed;
  void add(double px, double py, double pz) {
    x.insert(x.end(), {px, py, pz});
    h.push_back(1.3);
    spacing.push_back(1.0);
    failed.push_back(0);
  }
};

// The flags of every pair with an owned end, keyed (lower id, higher id) and stated from the lower
// id's side: kPairSideA means the lower id's stress acts.
std::map<std::pair<int, int>, std::uint8_t> pair_flags(const Cloud& c, std::size_t n_owned, bool visibility,
                                                       bool failed_carry_compression = true) {
  NeighbourList list;
  hvi::sph::build_neighbour_list(c.x, c.h, {}, n_owned, 2.0, 0.3, list);
  hvi::sph::PairActivityInput in;
  in.position = c.x;
  in.spacing = c.spacing;
  in.failed = c.failed;
  in.list = &list;
  in.visibility = visibility;
  in.failed_carry_compression = failed_carry_compression;
  std::vector<std::uint8_t> active;
  hvi::sph::compute_pair_activity(in, active);
  std::map<std::pair<int, int>, std::uint8_t> flags;
  for (std::size_t a = 0; a < n_owned; ++a)
    for (std::int32_t k = list.offsets[a]; k < list.offsets[a + 1]; ++k) {
      const int b = list.neighbours[k];
      const bool swapped = b < static_cast<int>(a);
      std::uint8_t f = active[k];
      if (swapped && (f == kPairSideA || f == kPairSideB)) f = f == kPairSideA ? kPairSideB : kPairSideA;
      flags[{std::min<int>(a, b), std::max<int>(a, b)}] = f;
    }
  return flags;
}

// The interacting pairs (any flag but kPairCut) as (lower id, higher id) sets.
std::set<std::pair<int, int>> active_pairs(const Cloud& c, std::size_t n_owned, bool visibility) {
  std::set<std::pair<int, int>> pairs;
  for (const auto& [pair, flag] : pair_flags(c, n_owned, visibility))
    if (flag != kPairCut) pairs.insert(pair);
  return pairs;
}

TEST(SphPairActivity, FailedParticleActsThroughItsOwnStressOnly) {
  Cloud c;
  for (int i = 0; i < 5; ++i) c.add(i, 0, 0);
  c.failed[2] = hvi::sph::Failed;
  c.failed[3] = hvi::sph::Failed;
  const auto flags = pair_flags(c, 5, false);
  EXPECT_EQ(flags.at({1, 2}), kPairSideB) << "intact 1 and failed 2: 2's stress acts, 1 does not see 2";
  EXPECT_EQ(flags.at({2, 4}), kPairSideA) << "failed 2 and intact 4";
  EXPECT_EQ(flags.at({2, 3}), kPairFull) << "two failed particles: both (compression-only) stresses";
  EXPECT_EQ(flags.at({0, 1}), kPairFull);
  EXPECT_EQ(flags.at({1, 3}), kPairSideB) << "across the failed particle, without the visibility criterion";
}

TEST(SphPairActivity, RemovedParticleAndTotalLagrangianFailureLeaveAllPairs) {
  Cloud c;
  for (int i = 0; i < 5; ++i) c.add(i, 0, 0);
  c.failed[2] = hvi::sph::Removed;
  for (const auto& [pair, flag] : pair_flags(c, 5, false))
    if (pair.first == 2 || pair.second == 2) {
      EXPECT_EQ(flag, kPairCut) << pair.first << "-" << pair.second;
    }
  EXPECT_EQ(pair_flags(c, 5, false).at({1, 3}), kPairFull);
  c.failed[2] = hvi::sph::Failed;
  for (const auto& [pair, flag] : pair_flags(c, 5, false, false))
    if (pair.first == 2 || pair.second == 2) {
      EXPECT_EQ(flag, kPairCut) << "bonds of a failed particle break: " << pair.first << "-" << pair.second;
    }
}

TEST(SphPairActivity, VisibilityCutsPairsBehindAFailedParticleOnly) {
  Cloud c;
  for (int i = 0; i < 5; ++i) c.add(i, 0, 0);  // a line 0-1-2-3-4
  c.add(1.0, 2.0, 0.0);                       // 5: off to the side of 1, in view of 3
  c.failed[2] = 1;
  const auto pairs = active_pairs(c, c.h.size(), true);
  EXPECT_FALSE(pairs.count({1, 3})) << "1 and 3 look at each other through the failed particle 2";
  EXPECT_TRUE(pairs.count({0, 1}));
  EXPECT_TRUE(pairs.count({3, 4}));
  EXPECT_TRUE(pairs.count({3, 5})) << "3 sees 5 past the failed particle's shadow";
}

TEST(SphPairActivity, DecisionDoesNotDependOnWhoListsThePairOrWhatIsOwned) {
  // The same cloud with every split into owned rows and ghost rows gives the same decision for
  // every pair listed under an owned row: a rank owning one end decides like a rank owning the other.
  Cloud c;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) c.add(0.9 * i + 0.05 * j, 0.9 * j, 0.1 * (i % 2));
  c.failed[5] = hvi::sph::Failed;
  c.failed[10] = hvi::sph::Failed;
  c.failed[15] = hvi::sph::Removed;
  const auto all = pair_flags(c, c.h.size(), true);
  for (std::size_t n_owned = 1; n_owned < c.h.size(); ++n_owned) {
    // Every pair with an owned end has the flag of the full decision, whichever end lists it.
    const auto part = pair_flags(c, n_owned, true);
    for (const auto& [pair, flag] : part) EXPECT_EQ(all.at(pair), flag) << "owned " << n_owned;
    for (const auto& [pair, flag] : all)
      if (static_cast<std::size_t>(pair.first) < n_owned) {
        EXPECT_TRUE(part.count(pair)) << "owned " << n_owned << " pair " << pair.first << "-" << pair.second;
      }
  }
}

TEST(SphPairActivity, ShadowTestIsSymmetricInThePair) {
  // a and c with a failed particle b close to c, a little off the line: seen from a, c hides in b's
  // shadow; seen from c, a does not. The pair must be cut whichever end lists it.
  Cloud c;
  c.add(0.0, 0.0, 0.0);   // a
  c.add(2.0, 0.0, 0.0);   // c
  c.add(1.7, 0.45, 0.0);  // b, failed
  c.failed[2] = 1;
  for (auto& h : c.h) h = 1.5;
  EXPECT_FALSE(active_pairs(c, 3, true).count({0, 1})) << "listed under a (both owned)";
  // Only c owned, a and b ghosts: the pair is listed under c.
  Cloud swapped;
  swapped.add(2.0, 0.0, 0.0);   // c
  swapped.add(0.0, 0.0, 0.0);   // a
  swapped.add(1.7, 0.45, 0.0);  // b
  swapped.failed[2] = 1;
  for (auto& h : swapped.h) h = 1.5;
  EXPECT_FALSE(active_pairs(swapped, 1, true).count({0, 1})) << "listed under c, a a ghost";
}

}  // namespace
