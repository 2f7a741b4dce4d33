#include "master/moea/polynomial_mutation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace evosig::moea {
namespace {

TEST(PolynomialDelta, MatchesTheFormula) {
  EXPECT_DOUBLE_EQ(PolynomialDelta(0.25, 10), std::pow(0.5, 1.0 / 11.0) - 1.0);
  EXPECT_DOUBLE_EQ(PolynomialDelta(0.75, 10), 1.0 - std::pow(0.5, 1.0 / 11.0));
  EXPECT_DOUBLE_EQ(PolynomialDelta(0.0, 10), -1.0);
  EXPECT_DOUBLE_EQ(PolynomialDelta(0.5, 10), 0.0);
  EXPECT_DOUBLE_EQ(PolynomialDelta(0.1, 20), std::pow(0.2, 1.0 / 21.0) - 1.0);
}

TEST(PolynomialDelta, MeanMagnitudeIsOneOverEtaPlusTwo) {
  // |delta| = 1 - v^(1/(eta+1)) with v uniform, whose mean is 1/(eta+2).
  random::Rng rng(2);
  for (double eta : {10.0, 20.0}) {
    double sum = 0.0;
    constexpr int kSamples = 200000;
    for (int i = 0; i < kSamples; ++i) sum += std::fabs(PolynomialDelta(rng.Uniform01(), eta));
    EXPECT_NEAR(sum / kSamples, 1.0 / (eta + 2.0), 0.01 / (eta + 2.0) * 3);
  }
}

TEST(PolynomialMutate, SimpleFormScalesDeltaByIntensityAndRangeThenClips) {
  random::Rng rng(3);
  for (double k : {0.25, 1.0, 4.0})
    for (int i = 0; i < 1000; ++i) {
      const double x = rng.Uniform(-1.0, 3.0);
      random::Rng copy = rng;
      const double got = PolynomialMutate(x, -1.0, 3.0, 10.0, PolynomialForm::kSimple, k, rng);
      const double want = std::clamp(x + k * PolynomialDelta(copy.Uniform01(), 10.0) * 4.0, -1.0, 3.0);
      ASSERT_EQ(got, want);
      ASSERT_EQ(rng.state(), copy.state());
    }
}

TEST(PolynomialMutate, DividesEtaReadingUsesEtaOverKAndAnUnscaledDelta) {
  random::Rng rng(4);
  for (double k : {0.25, 1.0, 4.0})
    for (int i = 0; i < 1000; ++i) {
      const double x = rng.Uniform01();
      random::Rng copy = rng;
      const double got =
          PolynomialMutate(x, 0.0, 1.0, 10.0, PolynomialForm::kSimple, k, rng, IntensityReading::kDividesEta);
      const double want = std::clamp(x + PolynomialDelta(copy.Uniform01(), 10.0 / k), 0.0, 1.0);
      ASSERT_EQ(got, want);
    }
  // At k = 1 both readings are the same operator.
  random::Rng a(5), b(5);
  EXPECT_EQ(PolynomialMutate(0.4, 0.0, 1.0, 10.0, PolynomialForm::kSimple, 1.0, a, IntensityReading::kDividesEta),
            PolynomialMutate(0.4, 0.0, 1.0, 10.0, PolynomialForm::kSimple, 1.0, b, IntensityReading::kScalesStep));
}

TEST(BoundaryAwarePolynomialDelta, MatchesDebsFormula) {
  const double x = 0.8, eta = 20.0, p = 1.0 / 21.0;
  EXPECT_DOUBLE_EQ(BoundaryAwarePolynomialDelta(x, 0.0, 1.0, 0.3, eta),
                   std::pow(0.6 + 0.4 * std::pow(0.2, 21.0), p) - 1.0);
  EXPECT_DOUBLE_EQ(BoundaryAwarePolynomialDelta(x, 0.0, 1.0, 0.9, eta),
                   1.0 - std::pow(0.2 + 0.8 * std::pow(0.8, 21.0), p));
}

TEST(BoundaryAwarePolynomialDelta, NeverLeavesTheBounds) {
  random::Rng rng(4);
  for (int i = 0; i < 100000; ++i) {
    const double x = rng.Uniform01();
    const double d = BoundaryAwarePolynomialDelta(x, 0.0, 1.0, rng.Uniform01(), 20.0);
    ASSERT_GE(x + d, -1e-12);
    ASSERT_LE(x + d, 1.0 + 1e-12);
  }
}

}  // namespace
}  // namespace evosig::moea
