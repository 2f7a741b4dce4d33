#include "master/moea/crowding.h"

#include <gtest/gtest.h>

#include <numeric>

namespace evosig::moea {
namespace {

std::vector<double> Crowding(const std::vector<Objectives>& front) {
  std::vector<std::size_t> all(front.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return CrowdingDistances(front, all);
}

TEST(Crowding, FrontsOfOneOrTwoAreVeryLarge) {
  EXPECT_EQ(Crowding({{1, 2}}), (std::vector<double>{kVeryLargeCrowding}));
  EXPECT_EQ(Crowding({{1, 2}, {2, 1}}), (std::vector<double>{kVeryLargeCrowding, kVeryLargeCrowding}));
}

TEST(Crowding, EvenlySpacedLine) {
  const auto d = Crowding({{0, 3}, {1, 2}, {2, 1}, {3, 0}});
  EXPECT_EQ(d[0], kVeryLargeCrowding);
  EXPECT_EQ(d[3], kVeryLargeCrowding);
  EXPECT_DOUBLE_EQ(d[1], 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(d[2], 4.0 / 3.0);
}

TEST(Crowding, UnevenFrontNormalisedPerObjective) {
  // obj0 range 10: member 1 gets (4-0)/10, member 2 (10-1)/10; obj1 range 10: member 1 (10-2)/10,
  // member 2 (6-0)/10.
  const auto d = Crowding({{0, 10}, {1, 6}, {4, 2}, {10, 0}});
  EXPECT_DOUBLE_EQ(d[1], 0.4 + 0.8);
  EXPECT_DOUBLE_EQ(d[2], 0.9 + 0.6);
  EXPECT_EQ(d[0], kVeryLargeCrowding);
  EXPECT_EQ(d[3], kVeryLargeCrowding);
}

TEST(Crowding, ConstantObjectiveAddsNothingButStillMarksBoundariesByPosition) {
  // obj1 is constant: no contribution, but (as in sferes2 and DEAP) its first and last member in
  // the stable order - positions 0 and 2 - are boundaries.
  const auto d = Crowding({{0, 5}, {2, 5}, {1, 5}});
  EXPECT_EQ(d[0], kVeryLargeCrowding);
  EXPECT_EQ(d[1], kVeryLargeCrowding);
  EXPECT_EQ(d[2], kVeryLargeCrowding);
  const auto line = Crowding({{0, 5}, {1, 5}, {3, 5}});
  EXPECT_DOUBLE_EQ(line[1], 1.0);
}

TEST(Crowding, DuplicatesShareTheirNeighbourhood) {
  const auto d = Crowding({{1, 1}, {1, 1}, {1, 1}, {0, 2}, {2, 0}});
  EXPECT_DOUBLE_EQ(d[0], 1.0);
  EXPECT_DOUBLE_EQ(d[1], 0.0);
  EXPECT_DOUBLE_EQ(d[2], 1.0);
  EXPECT_EQ(d[3], kVeryLargeCrowding);
  EXPECT_EQ(d[4], kVeryLargeCrowding);
}

TEST(Crowding, BoundaryStaysExactlyVeryLarge) {
  // Member 0 is a boundary on obj0 and inner on obj1; it must not become 1e14 + something.
  const auto d = Crowding({{0, 1}, {1, 0}, {2, 3}, {3, 2}});
  EXPECT_EQ(d[0], kVeryLargeCrowding);
  EXPECT_EQ(d[3], kVeryLargeCrowding);
  EXPECT_EQ(d[1], kVeryLargeCrowding);
  EXPECT_EQ(d[2], kVeryLargeCrowding);
}

TEST(Crowding, UsesOnlyTheGivenMembers) {
  const std::vector<Objectives> pop = {{100, 100}, {0, 3}, {-5, -5}, {1, 2}, {2, 1}, {3, 0}};
  const std::vector<std::size_t> front = {1, 3, 4, 5};
  const auto d = CrowdingDistances(pop, front);
  EXPECT_DOUBLE_EQ(d[1], 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(d[2], 4.0 / 3.0);
}

}  // namespace
}  // namespace evosig::moea
