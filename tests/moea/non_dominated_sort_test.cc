#include "master/moea/non_dominated_sort.h"

#include <gtest/gtest.h>

#include "common/random/rng.h"
#include "master/moea/dominance.h"

namespace evosig::moea {
namespace {

using Fronts = std::vector<std::vector<std::size_t>>;

TEST(Dominance, GreaterIsBetter) {
  EXPECT_TRUE(Dominates({2, 2}, {1, 2}));
  EXPECT_FALSE(Dominates({1, 2}, {2, 2}));
  EXPECT_FALSE(Dominates({1, 2}, {1, 2}));  // equal vectors do not dominate
  EXPECT_EQ(DominanceFlag({1, 3}, {2, 1}), 0);
  EXPECT_EQ(DominanceFlag({1, 1, 1}, {1, 1, 2}), -1);
}

TEST(NonDominatedSort, HandMadeLayers) {
  const std::vector<Objectives> pop = {{1, 5}, {2, 4}, {3, 3}, {1, 1}, {2, 2}, {0, 0}};
  EXPECT_EQ(NonDominatedFronts(pop), (Fronts{{0, 1, 2}, {4}, {3}, {5}}));
}

TEST(NonDominatedSort, DuplicatesShareAFront) {
  const std::vector<Objectives> pop = {{1, 1}, {0, 0}, {1, 1}, {1, 1}};
  EXPECT_EQ(NonDominatedFronts(pop), (Fronts{{0, 2, 3}, {1}}));
}

TEST(NonDominatedSort, ConstantObjectiveGivesAChain) {
  const std::vector<Objectives> pop = {{5, 1}, {5, 3}, {5, 2}};
  EXPECT_EQ(NonDominatedFronts(pop), (Fronts{{1}, {2}, {0}}));
}

TEST(NonDominatedSort, TiesOnOneObjective) {
  const std::vector<Objectives> pop = {{1, 1}, {1, 2}, {2, 1}};
  EXPECT_EQ(NonDominatedFronts(pop), (Fronts{{1, 2}, {0}}));
}

TEST(NonDominatedSort, EmptyPopulation) { EXPECT_TRUE(NonDominatedFronts({}).empty()); }

TEST(NonDominatedSort, RandomSetsSatisfyTheDefinition) {
  random::Rng rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Objectives> pop(60);
    for (auto& o : pop)
      o = {static_cast<double>(rng.Below(6)), static_cast<double>(rng.Below(6)), static_cast<double>(rng.Below(6))};
    const Fronts fronts = NonDominatedFronts(pop);
    std::vector<int> rank(pop.size(), -1);
    std::size_t total = 0;
    for (std::size_t f = 0; f < fronts.size(); ++f) {
      EXPECT_TRUE(std::is_sorted(fronts[f].begin(), fronts[f].end()));
      for (std::size_t i : fronts[f]) rank[i] = static_cast<int>(f);
      total += fronts[f].size();
    }
    ASSERT_EQ(total, pop.size());
    for (std::size_t p = 0; p < pop.size(); ++p) {
      bool dominated_by_previous = rank[p] == 0;
      for (std::size_t q = 0; q < pop.size(); ++q) {
        if (Dominates(pop[q], pop[p])) {
          EXPECT_LT(rank[q], rank[p]);
        }
        if (rank[q] == rank[p] - 1 && Dominates(pop[q], pop[p])) dominated_by_previous = true;
      }
      EXPECT_TRUE(dominated_by_previous) << "member " << p << " of front " << rank[p];
    }
  }
}

}  // namespace
}  // namespace evosig::moea
