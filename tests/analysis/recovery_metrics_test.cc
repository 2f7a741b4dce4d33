#include "master/analysis/recovery_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace evosig::analysis {
namespace {

TEST(GenerationsToThreshold, FirstGenerationAtOrAboveThreshold) {
  const std::vector<RecoveryPoint> s = {{0, 0.4}, {1, 0.7}, {2, 0.85}, {3, 0.9}, {4, 0.8}};
  EXPECT_EQ(GenerationsToThreshold(s, 0.85, 10000), 2);
  EXPECT_EQ(GenerationsToThreshold(s, 0.3, 10000), 0);
}

TEST(GenerationsToThreshold, NeverReachedGivesTheGenerationLimit) {
  const std::vector<RecoveryPoint> s = {{0, 0.1}, {5, 0.5}, {10, 0.84}};
  EXPECT_EQ(GenerationsToThreshold(s, 0.85, 10000), 10000);
  EXPECT_EQ(GenerationsToThreshold({}, 0.85, 10000), 10000);
  const std::vector<RecoveryPoint> nan = {{0, NAN}};
  EXPECT_EQ(GenerationsToThreshold(nan, 0.85, 7), 7);
}

TEST(GenerationsToThreshold, RejectsUnorderedSeries) {
  const std::vector<RecoveryPoint> s = {{0, 0.1}, {3, 0.5}, {2, 0.9}};
  EXPECT_THROW(GenerationsToThreshold(s, 0.85, 100), std::invalid_argument);
}

TEST(FinalProportion, LastPoint) {
  const std::vector<RecoveryPoint> s = {{0, 0.1}, {1, 0.95}, {2, 0.9}};
  EXPECT_EQ(FinalProportion(s), 0.9);
  EXPECT_TRUE(std::isnan(FinalProportion({})));
}

}  // namespace
}  // namespace evosig::analysis
