#include "master/moea/sbx.h"

#include <gtest/gtest.h>

#include <cmath>

namespace evosig::moea {
namespace {

// Deb's bounded SBX, written out separately for the check.
double BetaQ(double beta, double eta, double u) {
  const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
  return u <= 1.0 / alpha ? std::pow(u * alpha, 1.0 / (eta + 1.0))
                          : std::pow(1.0 / (2.0 - u * alpha), 1.0 / (eta + 1.0));
}

TEST(Sbx, ChildrenMatchTheFormula) {
  const double y1 = 0.2, y2 = 0.6, eta = 10.0;
  for (double u : {0.05, 0.3, 0.5, 0.77, 0.99}) {
    const auto [c1, c2] = SbxChildren(y1, y2, 0.0, 1.0, eta, u);
    EXPECT_DOUBLE_EQ(c1, 0.5 * (0.8 - BetaQ(1.0 + 2.0 * 0.2 / 0.4, eta, u) * 0.4)) << u;
    EXPECT_DOUBLE_EQ(c2, 0.5 * (0.8 + BetaQ(1.0 + 2.0 * 0.4 / 0.4, eta, u) * 0.4)) << u;
  }
}

TEST(Sbx, SymmetricBoundsGiveChildrenCentredOnTheParents) {
  for (double u : {0.1, 0.5, 0.9}) {
    const auto [c1, c2] = SbxChildren(0.4, 0.6, 0.0, 1.0, 20.0, u);
    EXPECT_NEAR(c1 + c2, 1.0, 1e-15);
  }
  // Far bounds and u = 0.5: the spread factor is 1, the children are the parents.
  const auto [c1, c2] = SbxChildren(0.4, 0.6, -1e9, 1e9, 20.0, 0.5);
  EXPECT_NEAR(c1, 0.4, 1e-12);
  EXPECT_NEAR(c2, 0.6, 1e-12);
}

TEST(Sbx, EqualGenesAreInheritedWithoutDrawing) {
  random::Rng rng(1);
  const random::Rng::State before = rng.state();
  double a = 0.3, b = 0.3;
  SbxCrossGene(a, b, 0.0, 1.0, 10.0, SbxEqualGenes::kInherit, rng);
  EXPECT_EQ(a, 0.3);
  EXPECT_EQ(b, 0.3);
  EXPECT_EQ(rng.state(), before);
}

TEST(Sbx, EqualGenesAreHalvedAsThe2014Sferes2DidWithoutDrawing) {
  // sferes2-2014: the children are fresh genomes (gen::Float() fills 0.5f) and the equal-gene branch
  // of CrossOver_f<sbx> writes nothing (bench/original/operator_compare.py measured it on their code).
  random::Rng rng(1);
  const random::Rng::State before = rng.state();
  for (double delta : {0.0, 1e-8, 1.1e-7}) {
    double a = 0.3, b = 0.3 + delta;
    SbxCrossGene(a, b, 0.0, 1.0, 10.0, SbxEqualGenes::kHalf, rng);
    EXPECT_EQ(a, 0.5);
    EXPECT_EQ(b, 0.5);
  }
  EXPECT_EQ(rng.state(), before);
  double a = 0.3, b = 0.3 + 1e-6;
  SbxCrossGene(a, b, 0.0, 1.0, 10.0, SbxEqualGenes::kHalf, rng);
  EXPECT_GT(std::min(a, b), 0.29);
  EXPECT_LT(std::max(a, b), 0.31);
}

TEST(Sbx, EqualGenesAreZeroedByTheEarlierReadingWithoutDrawing) {
  random::Rng rng(1);
  const random::Rng::State before = rng.state();
  for (double delta : {0.0, 1e-8, 1.1e-7}) {  // within FLT_EPSILON (1.19e-7) of each other
    double a = 0.3, b = 0.3 + delta;
    SbxCrossGene(a, b, 0.0, 1.0, 10.0, SbxEqualGenes::kZero, rng);
    EXPECT_EQ(a, 0.0);
    EXPECT_EQ(b, 0.0);
  }
  EXPECT_EQ(rng.state(), before);
  // Farther apart: crossed as usual.
  double a = 0.3, b = 0.3 + 1e-6;
  SbxCrossGene(a, b, 0.0, 1.0, 10.0, SbxEqualGenes::kZero, rng);
  EXPECT_GT(std::min(a, b), 0.29);
}

TEST(Sbx, ChildrenStayInBoundsAndKeepTheMeanOnAverage) {
  random::Rng rng(2);
  double mean_shift = 0.0;
  constexpr int kTrials = 100000;
  for (int i = 0; i < kTrials; ++i) {
    double a = rng.Uniform01(), b = rng.Uniform01();
    const double before = a + b;
    SbxCrossGene(a, b, 0.0, 1.0, 10.0, SbxEqualGenes::kInherit, rng);
    ASSERT_GE(std::min(a, b), 0.0);
    ASSERT_LE(std::max(a, b), 1.0);
    mean_shift += (a + b) - before;
  }
  // The bounds shrink the outer spread symmetrically on average over uniform parents.
  EXPECT_NEAR(mean_shift / kTrials, 0.0, 2e-3);
}

TEST(Sbx, CoinDecidesWhichChildGetsWhich) {
  random::Rng rng(3);
  int low_first = 0;
  for (int i = 0; i < 10000; ++i) {
    double a = 0.2, b = 0.7;
    SbxCrossGene(a, b, 0.0, 1.0, 10.0, SbxEqualGenes::kInherit, rng);
    low_first += a < b;
  }
  EXPECT_NEAR(low_first / 10000.0, 0.5, 0.03);
}

}  // namespace
}  // namespace evosig::moea
