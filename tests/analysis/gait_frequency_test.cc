#include "analysis/gait_frequency.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace evosig::analysis
