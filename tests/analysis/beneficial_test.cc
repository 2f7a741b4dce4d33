#include "master/analysis/beneficial.h"

#include <gtest/gtest.h>

#include <cmath>

namespace evosig::analysis {
namespace {

TEST(Beneficial, ThresholdsAreStrict) {
  EXPECT_TRUE(IsBeneficial(-0.99, 0.51, false));
  EXPECT_FALSE(IsBeneficial(-1.0, 0.9, false));  // f1 > -1, not ≥
  EXPECT_FALSE(IsBeneficial(0.1, 0.5, false));   // f2 > 0.5, not ≥
  EXPECT_FALSE(IsBeneficial(0.1, 0.9, true));    // dead: never beneficial
  EXPECT_TRUE(IsStrictlyBeneficial(-0.49, 0.6, false));
  EXPECT_FALSE(IsStrictlyBeneficial(-0.5, 0.6, false));
}

TEST(Beneficial, DeadMutantsCountInTheDenominator) {
  BeneficialCounts c;
  c.Add(-0.2, 0.7, false);  // both
  c.Add(-0.7, 0.6, false);  // beneficial only
  c.Add(-1.5, 0.9, false);  // lethal
  c.Add(-0.1, 0.9, true);   // dead
  c.Add(0.1, 0.4, false);   // similar gait
  EXPECT_EQ(c.mutants, 5u);
  EXPECT_EQ(c.dead, 1u);
  EXPECT_DOUBLE_EQ(c.Proportion(), 0.4);
  EXPECT_DOUBLE_EQ(c.StrictProportion(), 0.2);
  EXPECT_TRUE(std::isnan(BeneficialCounts{}.Proportion()));
}

}  // namespace
}  // namespace evosig::analysis
