#include "master/hexapod/hexapod_objectives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/random/rng.h"
#include "common/util/contact_bits.h"

namespace evosig::hexapod {
namespace {

v1::EvaluationResult Result(double x, double y, double angle, std::string contacts = std::string(2, '\0'),
                            bool dead = false) {
  v1::EvaluationResult r;
  r.set_x(x);
  r.set_y(y);
  r.set_angle_degrees(angle);
  r.set_contacts(std::move(contacts));
  r.set_dead(dead);
  return r;
}

std::vector<const v1::EvaluationResult*> Pointers(const std::vector<v1::EvaluationResult>& results) {
  std::vector<const v1::EvaluationResult*> p;
  for (const auto& r : results) p.push_back(&r);
  return p;
}

TEST(HexapodObjectives, DistanceToGoalRoundedToACentimetre) {
  const HexapodObjectiveSettings s;
  EXPECT_EQ(DistanceObjective(Result(3.0, 21.0, 0.0), s), -5.0);
  EXPECT_EQ(DistanceObjective(Result(0.0, 1.2346, 0.0), s), -23.77);  // 23.7654 m
  EXPECT_EQ(DistanceObjective(Result(0.0, 1.2340, 0.0), s), -23.77);  // 23.766 m
  EXPECT_EQ(DistanceObjective(Result(0.0, 1.2360, 0.0), s), -23.76);  // 23.764 m
  HexapodObjectiveSettings no_rounding;
  no_rounding.distance_resolution = 0.0;
  EXPECT_DOUBLE_EQ(DistanceObjective(Result(0.0, 1.2346, 0.0), no_rounding), -23.7654);
  HexapodObjectiveSettings other_goal;
  other_goal.goal_y = 10.0;
  EXPECT_EQ(DistanceObjective(Result(0.0, 4.0, 0.0), other_goal), -6.0);
}

TEST(HexapodObjectives, AngleRoundedToAHundredthOfADegree) {
  const HexapodObjectiveSettings s;
  EXPECT_EQ(AngleObjective(Result(0, 1, 12.3456), s), -12.35);
  EXPECT_EQ(AngleObjective(Result(0, 1, -12.3449), s), -12.34);
  EXPECT_EQ(AngleObjective(Result(0, 1, -0.004), s), 0.0);
  EXPECT_EQ(RoundTo(-1.23, 0.01), -1.23);  // the double nearest to -1.23, not -1.2300000000000002
}

TEST(HexapodObjectives, DiversityOnTinyHandMadeGaits) {
  // 16-entry gaits: B0 = 0, B1 = four ones, B2 = eight ones; the dead one is ignored even though
  // its gait has another length. N = 4.
  std::vector<v1::EvaluationResult> pop = {
      Result(0, 1, 0, std::string("\x00\x00", 2)), Result(0, 1, 0, std::string("\x0f\x00", 2)),
      Result(0, 1, 0, std::string("\xff\x00", 2)), Result(0, 1, 0, std::string("\xff\xff\xff", 3), true)};
  const auto objectives = HexapodObjectives(Pointers(pop), {});
  EXPECT_DOUBLE_EQ(objectives[0][2], (4.0 + 8.0) / 4.0);
  EXPECT_DOUBLE_EQ(objectives[1][2], (4.0 + 4.0) / 4.0);
  EXPECT_DOUBLE_EQ(objectives[2][2], (8.0 + 4.0) / 4.0);
  EXPECT_EQ(objectives[3], (moea::Objectives{-10000, -10000, -10000}));
}

TEST(HexapodObjectives, DeadAndNonFiniteGetTheDeadValue) {
  std::vector<v1::EvaluationResult> pop = {Result(0, 1, 0, std::string(2, '\0'), true),
                                           Result(std::numeric_limits<double>::quiet_NaN(), 1, 0), Result(0, 2, 0)};
  HexapodObjectiveSettings s;
  s.dead_value = -777;
  const auto objectives = HexapodObjectives(Pointers(pop), s);
  EXPECT_EQ(objectives[0], (moea::Objectives{-777, -777, -777}));
  EXPECT_EQ(objectives[1], (moea::Objectives{-777, -777, -777}));
  EXPECT_EQ(objectives[2], (moea::Objectives{-23.0, 0.0, 0.0}));
}

TEST(HexapodObjectives, DiversityAtPaperScale) {
  // 200 gaits of 2004 bits; individual i has its first i bits set, so Hamming(i, j) = |i - j|.
  std::vector<v1::EvaluationResult> pop;
  for (std::size_t i = 0; i < 200; ++i) {
    std::string bits(util::PackedBytes(2004), '\0');
    for (std::size_t k = 0; k < i; ++k) util::SetBit(bits, k);
    pop.push_back(Result(0, 1, 0, bits));
  }
  const auto objectives = HexapodObjectives(Pointers(pop), {});
  for (std::size_t i = 0; i < 200; ++i) {
    double sum = 0;
    for (std::size_t j = 0; j < 200; ++j) sum += std::fabs(static_cast<double>(i) - static_cast<double>(j));
    ASSERT_DOUBLE_EQ(objectives[i][2], sum / 200.0);
  }
}

TEST(HexapodObjectives, DiversityEqualsThePairwiseHammingSum) {
  random::Rng rng(12);
  std::vector<v1::EvaluationResult> pop;
  for (std::size_t i = 0; i < 60; ++i) {
    std::string bits(util::PackedBytes(2004), '\0');
    const double density = rng.Uniform01();
    for (std::size_t k = 0; k < 2004; ++k)
      if (rng.Bernoulli(density)) util::SetBit(bits, k);
    pop.push_back(Result(0, 1, 0, bits, rng.Bernoulli(0.2)));
  }
  const auto diversity = BehaviouralDiversity(Pointers(pop));
  for (std::size_t i = 0; i < pop.size(); ++i) {
    std::uint64_t sum = 0;
    if (!pop[i].dead())
      for (std::size_t j = 0; j < pop.size(); ++j)
        if (j != i && !pop[j].dead()) sum += util::HammingDistance(pop[i].contacts(), pop[j].contacts());
    ASSERT_EQ(diversity[i], static_cast<double>(sum) / 60.0) << i;
  }
}

TEST(HexapodObjectives, LivingGaitsOfDifferentLengthsAreAnError) {
  std::vector<v1::EvaluationResult> pop = {Result(0, 1, 0, std::string(2, '\0')),
                                           Result(0, 1, 0, std::string(3, '\0'))};
  EXPECT_THROW(HexapodObjectives(Pointers(pop), {}), std::invalid_argument);
}

}  // namespace
}  // namespace evosig::hexapod
