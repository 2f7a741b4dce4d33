#include "master/hexapod/champion.h"

#include <gtest/gtest.h>

namespace evosig::hexapod {
namespace {

v1::EvaluationResult Walker(double y, double angle, bool dead = false) {
  v1::EvaluationResult r;
  r.set_y(y);
  r.set_angle_degrees(angle);
  r.set_dead(dead);
  return r;
}

Champion Select(const std::vector<v1::EvaluationResult>& pop, const ChampionSettings& s = {}) {
  std::vector<const v1::EvaluationResult*> p;
  for (const auto& r : pop) p.push_back(&r);
  return SelectChampion(p, s);
}

TEST(Champion, BestDistanceAmongStraightWalkers) {
  const std::vector<v1::EvaluationResult> pop = {Walker(3.0, 5.0), Walker(2.0, 0.5), Walker(2.5, -1.0),
                                                 Walker(10.0, 0.0, true)};
  const Champion c = Select(pop);
  EXPECT_EQ(c.index, 2u);  // |delta| = 1 qualifies (inclusive); the dead one never does
  EXPECT_EQ(c.kind, ChampionKind::kQualified);
}

TEST(Champion, ThresholdIsAParameter) {
  const std::vector<v1::EvaluationResult> pop = {Walker(3.0, 5.0), Walker(2.0, 0.5)};
  ChampionSettings wide;
  wide.max_angle_degrees = 10.0;
  EXPECT_EQ(Select(pop, wide).index, 0u);
  EXPECT_EQ(Select(pop).index, 1u);
}

TEST(Champion, TiesAfterRoundingGoToTheLowestIndex) {
  const std::vector<v1::EvaluationResult> pop = {Walker(1.0, 5.0), Walker(2.001, 0.1), Walker(2.002, 0.2)};
  EXPECT_EQ(Select(pop).index, 1u);  // both round to 23.00 m from the goal
}

TEST(Champion, FallbackToSmallestAngleThenBestDistance) {
  const std::vector<v1::EvaluationResult> pop = {Walker(3.0, 5.0), Walker(1.0, -2.0), Walker(2.0, 2.0),
                                                 Walker(4.0, 0.0, true)};
  const Champion c = Select(pop);
  EXPECT_EQ(c.index, 2u);
  EXPECT_EQ(c.kind, ChampionKind::kSmallestAngleFallback);
}

TEST(Champion, AllDeadGivesIndexZero) {
  const std::vector<v1::EvaluationResult> pop = {Walker(3.0, 0.0, true), Walker(5.0, 0.0, true)};
  const Champion c = Select(pop);
  EXPECT_EQ(c.index, 0u);
  EXPECT_EQ(c.kind, ChampionKind::kAllDeadFallback);
}

TEST(Champion, EmptyPopulationIsAnError) { EXPECT_THROW(Select({}), std::invalid_argument); }

}  // namespace
}  // namespace evosig::hexapod
