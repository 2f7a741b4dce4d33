#include "master/moea/environmental_selection.h"

#include <gtest/gtest.h>

#include "master/moea/crowding.h"

namespace evosig::moea {
namespace {

TEST(RankAndSelect, KeepsWholeFrontsThatFit) {
  const std::vector<Objectives> pop = {{0, 0}, {3, 1}, {1, 3}, {1, 1}, {2, 2}, {5, 5}};
  // fronts: {5}, {1, 2, 4}, {3}, {0}
  const Ranking r = RankAndSelect(pop, 4);
  EXPECT_EQ(r.survivors, (std::vector<std::size_t>{5, 1, 2, 4}));
  EXPECT_EQ(r.rank, (std::vector<std::size_t>{3, 1, 1, 2, 1, 0}));
}

TEST(RankAndSelect, TruncatesTheLastFrontByDescendingCrowding) {
  // Front 0 = members 0..3 with crowding 1e14, 1.2, 1.5, 1e14; member 4 dominated.
  const std::vector<Objectives> pop = {{0, 10}, {1, 6}, {4, 2}, {10, 0}, {0, 0}};
  const Ranking r = RankAndSelect(pop, 3);
  EXPECT_EQ(r.survivors, (std::vector<std::size_t>{0, 3, 2}));  // very large ties by index, then 1.5
  EXPECT_DOUBLE_EQ(r.crowding[1], 1.2);
  EXPECT_DOUBLE_EQ(r.crowding[2], 1.5);
  EXPECT_EQ(r.crowding[4], kVeryLargeCrowding);  // alone in its front
  EXPECT_EQ(r.rank[4], 1u);
}

TEST(RankAndSelect, ExactFitAndOversizedKeep) {
  const std::vector<Objectives> pop = {{1, 0}, {0, 1}, {0, 0}};
  EXPECT_EQ(RankAndSelect(pop, 2).survivors, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(RankAndSelect(pop, 10).survivors, (std::vector<std::size_t>{0, 1, 2}));
}

TEST(RankAndSelect, AllDuplicatesKeepLowestIndicesAfterBoundaries) {
  // Five identical dead individuals: one front, boundaries are the first and last positions.
  const std::vector<Objectives> pop(5, Objectives{-10000, -10000, -10000});
  const Ranking r = RankAndSelect(pop, 3);
  EXPECT_EQ(r.survivors, (std::vector<std::size_t>{0, 4, 1}));
}

}  // namespace
}  // namespace evosig::moea
