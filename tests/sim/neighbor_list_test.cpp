// The Verlet neighbour list against a brute-force search over all pairs, on random piles that
// include grains far away (as quakes fling them), across rebuilds.

#include "sim/neighbor_list.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <utility>
#include <vector>

#include "sim/random.h"

namespace rubble::sim {
namespace {

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

constexpr double kSkin = 0.3;

// n grains of radius 0.4-1.2 scattered in a 40 m square (dense enough for many pairs), and a
// few far out: alone at 1e3 and -1e6 m, and a touching pair at (1e6, 1e6).
struct Pile {
  GrainModel model;
  GrainState state;
};

Pile randomPile(std::uint64_t seed, int n) {
  Rng rng(seed);
  Pile p;
  for (int i = 0; i < n; ++i) p.model.add(rng.uniform(0.4, 1.2), false, 1.0, 1.0);
  const double far[][2] = {{1e3, 0.0}, {-1e6, 3.0}, {1e6, 1e6}, {1e6 + 1.0, 1e6}};
  for (int k = 0; k < 4; ++k) p.model.add(0.5, false, 1.0, 1.0);
  p.state.resize(p.model.size());
  for (int i = 0; i < n; ++i) {
    p.state.x[i] = rng.uniform(-20.0, 20.0);
    p.state.y[i] = rng.uniform(-20.0, 20.0);
  }
  for (int k = 0; k < 4; ++k) {
    p.state.x[n + k] = far[k][0];
    p.state.y[n + k] = far[k][1];
  }
  return p;
}

// Every pair with |r_j - r_i| < R_i + R_j + skin, by trying them all.
PairSet bruteForce(const Pile& p, double skin) {
  PairSet out;
  const std::size_t n = p.model.size();
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j) {
      const double ex = p.state.x[j] - p.state.x[i], ey = p.state.y[j] - p.state.y[i];
      const double cut = p.model.radius[i] + p.model.radius[j] + skin;
      if (ex * ex + ey * ey < cut * cut) out.insert({i, j});
    }
  return out;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> listed(const NeighborList& list) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::size_t k = 0; k < list.size(); ++k) out.push_back({list.first()[k], list.second()[k]});
  return out;
}

NeighborList builtList(const Pile& p) {
  NeighborList list;
  const double rMax = *std::max_element(p.model.radius.begin(), p.model.radius.end());
  list.configure(kSkin, rMax, p.model.size());
  list.build(p.model, p.state);
  return list;
}

TEST(NeighborList, FindsExactlyThePairsOfABruteForceSearch) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const Pile p = randomPile(seed, 600);
    const NeighborList list = builtList(p);
    const auto got = listed(list);
    const PairSet expected = bruteForce(p, kSkin);
    EXPECT_GT(expected.size(), 300u) << "the pile should be dense enough to test anything";
    EXPECT_EQ(PairSet(got.begin(), got.end()), expected) << "seed " << seed;
    EXPECT_EQ(got.size(), expected.size()) << "no pair twice";
    EXPECT_TRUE(expected.count({602, 603})) << "the far pair at (1e6, 1e6)";
  }
}

TEST(NeighborList, PairsAreSortedWithIBelowJ) {
  const NeighborList list = builtList(randomPile(4, 600));
  const auto got = listed(list);
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_LT(got[k].first, got[k].second);
    if (k > 0) {
      EXPECT_LT(got[k - 1], got[k]) << "at " << k;
    }
  }
}

TEST(NeighborList, GrainsMovingLessThanHalfTheSkinMissNoContact) {
  // The Verlet guarantee behind the skin/2 rebuild rule: two grains that each moved less than
  // skin/2 closed their gap by less than skin, so every pair touching now was listed.
  Pile p = randomPile(5, 600);
  const NeighborList list = builtList(p);
  const auto got = listed(list);
  const PairSet at(got.begin(), got.end());
  Rng rng(55);
  const double step = 0.499 * kSkin;
  for (std::size_t i = 0; i < p.model.size(); ++i) {
    const double a = rng.uniform(0.0, 6.283185307179586);
    p.state.x[i] += step * std::cos(a);
    p.state.y[i] += step * std::sin(a);
  }
  std::size_t touching = 0;
  for (const auto& ij : bruteForce(p, 0.0)) {
    ++touching;
    EXPECT_TRUE(at.count(ij)) << ij.first << "," << ij.second;
  }
  EXPECT_GT(touching, 100u);
}

TEST(NeighborList, RebuildAfterMovingPastHalfTheSkinMatchesBruteForceAndKeepsHistory) {
  Pile p = randomPile(6, 600);
  NeighborList list = builtList(p);
  EXPECT_EQ(list.builds(), 1);
  // Tag every pair's history with a value of its own, and mark every third as touching.
  auto tag = [](std::uint32_t i, std::uint32_t j) { return 1e-3 * i + 1e-7 * j; };
  for (std::size_t k = 0; k < list.size(); ++k) {
    list.history()[k] = tag(list.first()[k], list.second()[k]);
    list.touching()[k] = k % 3 == 0;
  }
  const auto before = listed(list);
  std::vector<std::uint8_t> touchedBefore(list.touching(), list.touching() + list.size());
  // Move every grain by up to a whole skin (beyond skin/2 for most): the old list is stale.
  Rng rng(66);
  double moved2 = 0.0;
  for (std::size_t i = 0; i < p.model.size(); ++i) {
    const double dx = rng.uniform(-kSkin, kSkin), dy = rng.uniform(-kSkin, kSkin);
    p.state.x[i] += dx;
    p.state.y[i] += dy;
    moved2 = std::max(moved2, dx * dx + dy * dy);
  }
  ASSERT_GT(moved2, list.staleLimit2()[0]);
  list.build(p.model, p.state);
  EXPECT_EQ(list.builds(), 2);
  const auto after = listed(list);
  const PairSet expected = bruteForce(p, kSkin);
  EXPECT_EQ(PairSet(after.begin(), after.end()), expected);
  EXPECT_TRUE(std::is_sorted(after.begin(), after.end()));
  // Surviving pairs carry their history and touching flag; new pairs start from zero.
  std::size_t survivors = 0, fresh = 0;
  for (std::size_t k = 0; k < after.size(); ++k) {
    const auto it = std::lower_bound(before.begin(), before.end(), after[k]);
    if (it != before.end() && *it == after[k]) {
      ++survivors;
      EXPECT_EQ(list.history()[k], tag(after[k].first, after[k].second));
      EXPECT_EQ(list.touching()[k], touchedBefore[it - before.begin()]);
    } else {
      ++fresh;
      EXPECT_EQ(list.history()[k], 0.0);
      EXPECT_EQ(list.touching()[k], 0);
    }
  }
  EXPECT_GT(survivors, 100u);
  EXPECT_GT(fresh, 10u);
}

TEST(NeighborList, StaleLimitIsHalfTheSkinSquared) {
  const Pile p = randomPile(7, 50);
  NeighborList list;
  list.configure(0.3, 1.2, p.model.size());
  for (std::size_t i = 0; i < p.model.size(); ++i)
    EXPECT_DOUBLE_EQ(list.staleLimit2()[i], 0.15 * 0.15) << "before any build, grain " << i;
  list.build(p.model, p.state);
  for (std::size_t i = 0; i < p.model.size(); ++i)
    EXPECT_DOUBLE_EQ(list.staleLimit2()[i], 0.15 * 0.15) << "grain " << i;
}

// Margins of their own: grain i gets h_i = 0.01 .. 0.14 m (and a few out of range, clamped).
std::vector<double> someMargins(std::size_t n) {
  std::vector<double> h(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = 0.01 + 0.13 * static_cast<double>(i % 7) / 6.0;
  h[3] = -1.0;                                       // clamped to 0
  h[5] = 5.0;                                        // clamped to skin/2
  h[8] = std::numeric_limits<double>::quiet_NaN();  // taken as skin/2
  return h;
}

TEST(NeighborList, MarginsOfTheirOwnListExactlyThePairsWithinTheSumOfBoth) {
  for (std::uint64_t seed : {11, 12}) {
    const Pile p = randomPile(seed, 600);
    std::vector<double> h = someMargins(p.model.size());
    NeighborList list;
    list.configure(kSkin, 1.2, p.model.size());
    list.build(p.model, p.state, h.data());
    h[3] = 0.0;
    h[5] = h[8] = 0.5 * kSkin;
    PairSet expected;
    const std::size_t n = p.model.size();
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j) {
        const double ex = p.state.x[j] - p.state.x[i], ey = p.state.y[j] - p.state.y[i];
        const double cut = p.model.radius[i] + h[i] + (p.model.radius[j] + h[j]);
        if (ex * ex + ey * ey < cut * cut) expected.insert({i, j});
      }
    const auto got = listed(list);
    EXPECT_EQ(PairSet(got.begin(), got.end()), expected) << "seed " << seed;
    EXPECT_TRUE(std::is_sorted(got.begin(), got.end()));
    EXPECT_LT(expected.size(), bruteForce(p, kSkin).size()) << "thinner margins, fewer pairs";
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(list.staleLimit2()[i], h[i] * h[i]) << i;
  }
}

TEST(NeighborList, GrainsWithinTheirOwnMarginsMissNoContact) {
  // The guarantee behind the per-grain rule: grains i and j that moved less than h_i and h_j
  // closed their gap by less than h_i + h_j, so every pair touching now was listed.
  Pile p = randomPile(13, 600);
  const std::vector<double> h = someMargins(p.model.size());
  NeighborList list;
  list.configure(kSkin, 1.2, p.model.size());
  list.build(p.model, p.state, h.data());
  const auto got = listed(list);
  const PairSet at(got.begin(), got.end());
  Rng rng(56);
  for (std::size_t i = 0; i < p.model.size(); ++i) {
    const double a = rng.uniform(0.0, 6.283185307179586);
    const double step = 0.999 * std::sqrt(list.staleLimit2()[i]);
    p.state.x[i] += step * std::cos(a);
    p.state.y[i] += step * std::sin(a);
  }
  std::size_t touching = 0;
  for (const auto& ij : bruteForce(p, 0.0)) {
    ++touching;
    EXPECT_TRUE(at.count(ij)) << ij.first << "," << ij.second;
  }
  EXPECT_GT(touching, 50u);
}

}  // namespace
}  // namespace rubble::sim
