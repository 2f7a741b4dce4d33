// f1 and f2 of protocol §7 on hand-computed cases. With N entries, Roulston's terms are
// (S - 1)/(2N) for an entropy and (S_a + S_b - S_joint - 1)/(2N) for a joint entropy.
#include "master/analysis/signature_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace evosig::analysis {
namespace {

std::string Byte(unsigned value) { return std::string(1, static_cast<char>(value)); }

const double kLn2 = std::log(2.0);

TEST(PerformanceChange, RelativeChangeOfForwardDisplacement) {
  EXPECT_DOUBLE_EQ(PerformanceChange(1.5, 1.2), -0.2);
  EXPECT_DOUBLE_EQ(PerformanceChange(2.0, 3.0), 0.5);
  EXPECT_DOUBLE_EQ(PerformanceChange(2.0, -2.0), -2.0);   // lethal: f1 < -1
  EXPECT_DOUBLE_EQ(PerformanceChange(-1.0, -2.0), -1.0);  // |P|: further backward is worse
}

TEST(PerformanceChange, ZeroOrNonFiniteParentStaysFinite) {
  EXPECT_EQ(PerformanceChange(0.0, 0.0), 0.0);
  EXPECT_EQ(PerformanceChange(0.0, 0.3), kSaturatedPerformanceChange);
  EXPECT_EQ(PerformanceChange(0.0, -0.3), -kSaturatedPerformanceChange);
  EXPECT_EQ(PerformanceChange(1e-320, 1.0), kSaturatedPerformanceChange);
  EXPECT_EQ(PerformanceChange(1.0, std::numeric_limits<double>::quiet_NaN()), -kSaturatedPerformanceChange);
  EXPECT_EQ(PerformanceChange(std::numeric_limits<double>::infinity(), 1.0), -kSaturatedPerformanceChange);
}

TEST(CorrectedEntropy, AddsRoulstonTerm) {
  // 0x01: one bit of 8 set. S = 2.
  const double p = 1.0 / 8.0;
  EXPECT_NEAR(CorrectedEntropy(Byte(0x01), 8), -(p * std::log(p) + (1 - p) * std::log(1 - p)) + 1.0 / 16.0, 1e-15);
  EXPECT_EQ(CorrectedEntropy(Byte(0x00), 8), 0.0);  // S = 1: no correction
  EXPECT_EQ(CorrectedEntropy(Byte(0xff), 8), 0.0);
}

TEST(CorrectedJointEntropy, IndependentBitsLoseOneCorrectionStep) {
  // 0x33 = bits 1100 1100 (LSB first), 0x55 = 1010 1010: every pair appears twice: ln 4 raw,
  // correction (2 + 2 - 4 - 1)/16 = -1/16.
  EXPECT_NEAR(CorrectedJointEntropy(Byte(0x33), Byte(0x55), 8), 2 * kLn2 - 1.0 / 16.0, 1e-15);
}

TEST(GaitDiversity, IdenticalVectorsGiveExactlyZero) {
  // H(B,B) = H(B) raw and (S + S - S - 1)/2N = (S - 1)/2N: MI = H(B), f2 = 0 exactly.
  EXPECT_EQ(GaitDiversity(Byte(0x0f), Byte(0x0f), 8), 0.0);
  EXPECT_EQ(GaitDiversity(Byte(0x01), Byte(0x01), 8), 0.0);
  std::string gait(251, '\0');
  for (std::size_t i = 0; i < gait.size(); ++i) gait[i] = static_cast<char>((i * 37 + 11) % 256);
  EXPECT_EQ(GaitDiversity(gait, gait, 2004), 0.0);
}

TEST(GaitDiversity, ComplementaryVectorsShareAllInformation) {
  // Each determines the other: H(B,B') = ln2 + (2 + 2 - 2 - 1)/16 = H(B) → f2 = 0.
  EXPECT_NEAR(GaitDiversity(Byte(0x0f), Byte(0xf0), 8), 0.0, 1e-15);
}

TEST(GaitDiversity, ConstantVectors) {
  EXPECT_EQ(GaitDiversity(Byte(0x00), Byte(0x00), 8), 0.0);
  EXPECT_EQ(GaitDiversity(Byte(0xff), Byte(0xff), 8), 0.0);
  EXPECT_EQ(GaitDiversity(Byte(0x00), Byte(0xff), 8), 1.0);  // max H = 0, B ≠ B'
  // One constant: H = 0, H' = ln2 + 1/16, H(B,B') = ln2 + (1 + 2 - 2 - 1)/16 = ln2:
  // MI = 1/16, f2 = 1 - (1/16)/(ln2 + 1/16): the corrections keep it just below 1.
  const double expected = 1.0 - (1.0 / 16.0) / (kLn2 + 1.0 / 16.0);
  EXPECT_NEAR(GaitDiversity(Byte(0x00), Byte(0x0f), 8), expected, 1e-15);
  EXPECT_NEAR(GaitDiversity(Byte(0x0f), Byte(0x00), 8), expected, 1e-15);
}

TEST(GaitDiversity, IndependentVectors) {
  // H = H' = ln2 + 1/16, H(B,B') = ln4 - 1/16: MI = 3/16, f2 = 1 - (3/16)/(ln2 + 1/16) ≈ 0.752.
  const double expected = 1.0 - (3.0 / 16.0) / (kLn2 + 1.0 / 16.0);
  EXPECT_NEAR(GaitDiversity(Byte(0x33), Byte(0x55), 8), expected, 1e-15);
  EXPECT_NEAR(expected, 0.75187, 1e-5);
}

TEST(GaitDiversity, OnlyTheFirstEntriesCount) {
  // 4 entries: 0x03 → 1100, 0xf5 → 1010 (its upper bits 1111 are beyond the vector): independent,
  // N = 4, so the correction steps are 1/8.
  const double expected = 1.0 - (3.0 / 8.0) / (kLn2 + 1.0 / 8.0);
  EXPECT_NEAR(GaitDiversity(Byte(0x03), Byte(0xf5), 4), expected, 1e-15);
}

TEST(GaitDiversity, PartialDependenceLiesBetween) {
  // 0x0f vs 0x1f: one bit differs out of 8.
  const double f2 = GaitDiversity(Byte(0x0f), Byte(0x1f), 8);
  EXPECT_GT(f2, 0.0);
  EXPECT_LT(f2, 1.0 - (3.0 / 16.0) / (kLn2 + 1.0 / 16.0));
}

TEST(GaitDiversity, RejectsShortVectors) {
  EXPECT_THROW(GaitDiversity(Byte(0x0f), Byte(0x0f), 9), std::invalid_argument);
  EXPECT_THROW(GaitDiversity(std::string(250, '\0'), std::string(251, '\0'), 2004), std::invalid_argument);
}

}  // namespace
}  // namespace evosig::analysis
