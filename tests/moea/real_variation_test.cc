#include "master/moea/real_variation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace evosig::moea {
namespace {

// E[min(k |delta|, cap)] for the simple polynomial delta: |delta| = 1 - v^(1/(eta+1)), v uniform.
double ExpectedClippedChange(double k, double eta, double cap) {
  constexpr int kSteps = 1000000;
  double sum = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    const double v = (i + 0.5) / kSteps;
    sum += std::min(k * (1.0 - std::pow(v, 1.0 / (eta + 1.0))), cap);
  }
  return sum / kSteps;
}

TEST(ScaledProbability, MultipliesAndCaps) {
  EXPECT_DOUBLE_EQ(ScaledProbability(0.1, 0.25), 0.025);
  EXPECT_DOUBLE_EQ(ScaledProbability(0.1, 4.0), 0.4);
  EXPECT_DOUBLE_EQ(ScaledProbability(0.3, 4.0), 1.0);
}

class RealMutationIntensity : public ::testing::TestWithParam<double> {};

TEST_P(RealMutationIntensity, RateAndMeanPerturbationScaleWithK) {
  const double k = GetParam();
  RealVariationSettings settings;  // protocol §4: p 0.1, eta 10, [0, 1], simple form
  constexpr std::size_t kGenes = 200000;
  std::vector<double> genes(kGenes, 0.5);
  random::Rng rng(17);
  MutateRealGenes(genes, settings, k, rng);
  std::size_t changed = 0;
  double total_change = 0.0;
  for (double g : genes) {
    ASSERT_GE(g, 0.0);
    ASSERT_LE(g, 1.0);
    if (g != 0.5) {
      ++changed;
      total_change += std::fabs(g - 0.5);
    }
  }
  const double rate = static_cast<double>(changed) / kGenes;
  const double p = std::min(1.0, 0.1 * k);
  EXPECT_NEAR(rate, p, 5.0 * std::sqrt(p * (1 - p) / kGenes));
  const double mean = total_change / static_cast<double>(changed);
  const double expected = ExpectedClippedChange(k, 10.0, 0.5);  // the clip sits 0.5 away
  EXPECT_NEAR(mean, expected, 0.03 * expected);
  if (k == 0.25) {
    EXPECT_NEAR(expected, 0.25 / 12.0, 1e-6);  // never clipped: k / (eta + 2)
  }
}

INSTANTIATE_TEST_SUITE_P(SpecIntensities, RealMutationIntensity, ::testing::Values(0.25, 1.0, 4.0));

TEST(CrossRealGenes, PairProbabilityAndGeneProbability) {
  RealVariationSettings settings;
  settings.crossover_probability = 0.1;
  random::Rng rng(5);
  int crossed = 0;
  constexpr int kPairs = 20000;
  for (int i = 0; i < kPairs; ++i) {
    std::vector<double> a(5, 0.2), b(5, 0.8);
    CrossRealGenes(a, b, settings, rng);
    // sferes2 form: a crossed pair has every gene crossed.
    const auto moved = std::count_if(a.begin(), a.end(), [](double g) { return g != 0.2 && g != 0.8; });
    if (moved > 0) {
      ++crossed;
      EXPECT_EQ(moved, 5);
    }
  }
  EXPECT_NEAR(crossed / static_cast<double>(kPairs), 0.1, 0.01);

  settings.crossover_probability = 1.0;
  settings.crossover_gene_probability = 0.5;
  std::size_t genes_crossed = 0;
  for (int i = 0; i < 2000; ++i) {
    std::vector<double> a(10, 0.2), b(10, 0.8);
    CrossRealGenes(a, b, settings, rng);
    for (std::size_t g = 0; g < a.size(); ++g) {
      genes_crossed += a[g] != 0.2 && a[g] != 0.8;
    }
  }
  EXPECT_NEAR(genes_crossed / 20000.0, 0.5, 0.02);
}

TEST(CrossRealGenes, RejectsDifferentLengths) {
  std::vector<double> a(3, 0.1), b(4, 0.2);
  random::Rng rng(1);
  EXPECT_THROW(CrossRealGenes(a, b, {}, rng), std::invalid_argument);
}

}  // namespace
}  // namespace evosig::moea
