#include "master/moea/tournament.h"

#include <gtest/gtest.h>

#include <map>

namespace evosig::moea {
namespace {

TEST(Tournament, DominanceBeatsCrowding) {
  const std::vector<Objectives> objs = {{2, 2}, {1, 1}};
  const std::vector<double> crowd = {0.0, 1e14};
  random::Rng rng(1);
  const random::Rng::State before = rng.state();
  EXPECT_EQ(TournamentWinner(0, 1, objs, crowd, rng), 0u);
  EXPECT_EQ(TournamentWinner(1, 0, objs, crowd, rng), 0u);
  EXPECT_EQ(rng.state(), before);  // no coin needed
}

TEST(Tournament, LargerCrowdingWinsWhenNeitherDominates) {
  const std::vector<Objectives> objs = {{2, 1}, {1, 2}};
  const std::vector<double> crowd = {0.5, 0.7};
  random::Rng rng(1);
  EXPECT_EQ(TournamentWinner(0, 1, objs, crowd, rng), 1u);
  EXPECT_EQ(TournamentWinner(1, 0, objs, crowd, rng), 1u);
}

TEST(Tournament, FairCoinOnFullTie) {
  const std::vector<Objectives> objs = {{1, 1}, {1, 1}};
  const std::vector<double> crowd = {0.5, 0.5};
  random::Rng rng(3);
  int first = 0;
  constexpr int kTrials = 20000;
  for (int t = 0; t < kTrials; ++t) {
    random::Rng copy = rng;
    const std::size_t w = TournamentWinner(0, 1, objs, crowd, rng);
    copy.Below(2);
    ASSERT_EQ(rng.state(), copy.state());  // exactly one coin drawn
    first += w == 0;
  }
  EXPECT_NEAR(static_cast<double>(first) / kTrials, 0.5, 0.015);
}

TEST(MatingPairs, FollowsTheTwoPermutations) {
  // All mutually non-dominated with distinct crowding: T(x, y) is the larger crowding.
  constexpr std::size_t n = 12;
  std::vector<Objectives> objs(n);
  std::vector<double> crowd(n);
  for (std::size_t i = 0; i < n; ++i) {
    objs[i] = {static_cast<double>(i), -static_cast<double>(i)};
    crowd[i] = static_cast<double>((i * 7) % n);
  }
  random::Rng rng(11);
  random::Rng copy = rng;
  const auto pairs = SelectMatingPairs(objs, crowd, rng);
  const auto a1 = copy.Permutation(n);
  const auto a2 = copy.Permutation(n);
  auto t = [&](std::size_t x, std::size_t y) { return crowd[x] > crowd[y] ? x : y; };
  ASSERT_EQ(pairs.size(), n / 2);
  for (std::size_t i = 0; i < n; i += 4) {
    EXPECT_EQ(pairs[i / 2], std::make_pair(t(a1[i], a1[i + 1]), t(a1[i + 2], a1[i + 3])));
    EXPECT_EQ(pairs[i / 2 + 1], std::make_pair(t(a2[i], a2[i + 1]), t(a2[i + 2], a2[i + 3])));
  }
  EXPECT_EQ(rng.state(), copy.state());  // no coins: crowding always decided
}

TEST(MatingPairs, EveryParentEntersExactlyTwoTournaments) {
  // Parent 5 dominates everyone, so it wins both of its tournaments and nothing else.
  constexpr std::size_t n = 20;
  std::vector<Objectives> objs(n, Objectives{0, 0});
  objs[5] = {1, 1};
  const std::vector<double> crowd(n, 1.0);
  random::Rng rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    int wins = 0;
    for (const auto& [a, b] : SelectMatingPairs(objs, crowd, rng)) wins += (a == 5) + (b == 5);
    ASSERT_EQ(wins, 2);
  }
}

TEST(MatingPairs, RejectsSizesNotMultipleOfFour) {
  std::vector<Objectives> objs(6, Objectives{0});
  std::vector<double> crowd(6, 0.0);
  random::Rng rng(1);
  EXPECT_THROW(SelectMatingPairs(objs, crowd, rng), std::invalid_argument);
}

}  // namespace
}  // namespace evosig::moea
