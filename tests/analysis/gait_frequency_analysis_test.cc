#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "master/analysis/gait_frequency.h"

namespace evosig::analysis {
namespace {

constexpr double kControlStep = 0.015;
constexpr std::size_t kSteps = 334;

std::vector<double> Sine(double hz, double amplitude, double offset, double phase = 0.3) {
  std::vector<double> s;
  for (std::size_t t = 0; t < kSteps; ++t)
    s.push_back(offset + amplitude * std::sin(2 * std::numbers::pi * hz * t * kControlStep + phase));
  return s;
}

TEST(DominantFrequency, SineOnABin) {
  // 334 samples of 15 ms = 5.01 s: bins are 1/5.01 Hz apart; 5 bins = 0.998 Hz.
  const double hz = 5.0 / (kSteps * kControlStep);
  EXPECT_NEAR(DominantFrequency(Sine(hz, 0.4, 0.0), kControlStep), hz, 1e-9);
  EXPECT_NEAR(DominantFrequency(Sine(hz, 0.4, 0.0), kControlStep, false), hz, 1e-12);
}

TEST(DominantFrequency, InterpolatesBetweenBinsAndIgnoresOffset) {
  // 1 Hz (the CPG's) and 3.81 Hz (the paper's SUPG median) lie between bins; a large offset is DC.
  for (double hz : {1.0, 2.44, 3.81}) {
    const double interpolated = DominantFrequency(Sine(hz, 0.3, 5.0), kControlStep);
    const double bin_only = DominantFrequency(Sine(hz, 0.3, 5.0), kControlStep, false);
    EXPECT_NEAR(interpolated, hz, 0.05) << hz;
    EXPECT_NEAR(bin_only, hz, 0.5 / (kSteps * kControlStep) + 1e-9) << hz;
  }
}

TEST(DominantFrequency, StrongestOfTwoComponents) {
  std::vector<double> s = Sine(1.0, 0.2, 0.0);
  const std::vector<double> strong = Sine(4.0, 0.6, 0.0, 1.1);
  for (std::size_t i = 0; i < s.size(); ++i) s[i] += strong[i];
  EXPECT_NEAR(DominantFrequency(s, kControlStep), 4.0, 0.05);
}

TEST(DominantFrequency, ConstantOrTooShortSignal) {
  EXPECT_EQ(DominantFrequency(std::vector<double>(kSteps, 0.7), kControlStep), 0.0);
  EXPECT_EQ(DominantFrequency(std::vector<double>{1, 2, 3}, kControlStep), 0.0);
  EXPECT_THROW(DominantFrequency(Sine(1, 1, 0), 0.0), std::invalid_argument);
}

// The authors' count (Simu::servo_frequency): onsets of a descending segment.
TEST(DescendingOnsets, CountsTheLocalMaximaOfASine) {
  // 3.81 Hz over 5.01 s: maxima at (k + 1/4)/f - phase; phase 0.3 rad puts none at the ends.
  const auto s = Sine(3.81, 0.4, 0.0);
  int maxima = 0;
  for (std::size_t t = 1; t + 1 < s.size(); ++t) maxima += s[t] > s[t - 1] && s[t] > s[t + 1];
  EXPECT_EQ(DescendingOnsets(s), maxima);
  EXPECT_EQ(maxima, 19);
}

TEST(DescendingOnsets, APlateauThenADescentCountsAndTheFirstDirectionDoesNot) {
  // Falls from the start: the first direction has no predecessor, so no onset.
  EXPECT_EQ(DescendingOnsets(std::vector<double>{3, 2, 1, 0}), 0);
  // The original records the t = 0 sample twice: the repeat makes a plateau, and the descent counts.
  EXPECT_EQ(DescendingOnsets(std::vector<double>{3, 3, 2, 1, 0}), 1);
  // Rise, plateau, fall: one onset (the end of the plateau), not two.
  EXPECT_EQ(DescendingOnsets(std::vector<double>{0, 1, 1, 1, 0, -1}), 1);
  // Zero-order hold of a square wave: every falling edge after a plateau counts.
  EXPECT_EQ(DescendingOnsets(std::vector<double>{0, 0, 1, 1, 0, 0, 1, 1, 0, 0}), 2);
  EXPECT_EQ(DescendingOnsets(std::vector<double>{}), 0);
  EXPECT_EQ(DescendingOnsets(std::vector<double>{1}), 0);
  EXPECT_EQ(DescendingOnsets(std::vector<double>(50, 0.2)), 0);
}

}  // namespace
}  // namespace evosig::analysis
