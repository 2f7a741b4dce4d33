// Mann–Whitney U and Kruskal–Wallis against SciPy 1.10.1 (Debian 12's python3-scipy); every
// constant below was printed by the call in the comment next to it.
#include "master/analysis/rank_tests.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace evosig::analysis {
namespace {

const std::vector<double> kA = {1.2, 3.4, 2.2, 5.0, 4.1, 3.4};  // ties within and across samples
const std::vector<double> kB = {0.5, 2.2, 1.1, 3.4, 0.9};

TEST(MannWhitneyU, MatchesScipyWithContinuity) {
  // scipy.stats.mannwhitneyu(kA, kB, alternative='two-sided', method='asymptotic',
  //                          use_continuity=True) -> (25.5, 0.06476896969888761)
  const MannWhitneyResult r = MannWhitneyU(kA, kB);
  EXPECT_EQ(r.n_a, 6u);
  EXPECT_EQ(r.n_b, 5u);
  EXPECT_DOUBLE_EQ(r.u, 25.5);
  EXPECT_NEAR(r.p_value, 0.06476896969888761, 1e-14);
  EXPECT_DOUBLE_EQ(r.effect_size, 25.5 / 30.0);
}

TEST(MannWhitneyU, OtherTailReportsUOfFirstSample) {
  // scipy.stats.mannwhitneyu(kB, kA, alternative='two-sided', method='asymptotic',
  //                          use_continuity=True) -> (4.5, 0.06476896969888761)
  const MannWhitneyResult r = MannWhitneyU(kB, kA);
  EXPECT_DOUBLE_EQ(r.u, 4.5);
  EXPECT_NEAR(r.p_value, 0.06476896969888761, 1e-14);
  EXPECT_DOUBLE_EQ(r.effect_size, 4.5 / 30.0);
}

TEST(MannWhitneyU, MatchesScipyWithoutContinuity) {
  // scipy.stats.mannwhitneyu(kA, kB, alternative='two-sided', method='asymptotic',
  //                          use_continuity=False) -> (25.5, 0.052477978971014166); same p for (kB, kA)
  EXPECT_NEAR(MannWhitneyU(kA, kB, false).p_value, 0.052477978971014166, 1e-14);
  EXPECT_NEAR(MannWhitneyU(kB, kA, false).p_value, 0.052477978971014166, 1e-14);
}

// Capped recovery times (10000 = never reached), 20 replicates each: heavy ties.
const std::vector<double> kRecoveryA = {10000, 10000, 373,   512,   10000, 800,   10000, 10000, 1200,  10000,
                                        950,   10000, 10000, 10000, 640,   10000, 10000, 2000,  10000, 10000};
const std::vector<double> kRecoveryB = {10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000, 10000,
                                        10000, 10000, 10000, 10000, 5000,  7000,  9000,  3000,  8000,  6000};

TEST(MannWhitneyU, MatchesScipyOnHeavilyTiedRecoveryTimes) {
  // scipy.stats.mannwhitneyu(kRecoveryA, kRecoveryB, alternative='two-sided',
  //                          method='asymptotic') -> (169.0, 0.32154335766257247)
  const MannWhitneyResult r = MannWhitneyU(kRecoveryA, kRecoveryB);
  EXPECT_DOUBLE_EQ(r.u, 169.0);
  EXPECT_NEAR(r.p_value, 0.32154335766257247, 1e-14);
}

TEST(MannWhitneyU, DegenerateSamples) {
  const std::vector<double> same = {2.0, 2.0, 2.0};
  const MannWhitneyResult tied = MannWhitneyU(same, same);
  EXPECT_EQ(tied.p_value, 1.0);
  EXPECT_DOUBLE_EQ(tied.effect_size, 0.5);
  const MannWhitneyResult empty = MannWhitneyU({}, same);
  EXPECT_TRUE(std::isnan(empty.p_value));
  // Complete separation, 20 vs 20: p tiny but positive, effect size 1.
  std::vector<double> low, high;
  for (int i = 0; i < 20; ++i) {
    low.push_back(i);
    high.push_back(100 + i);
  }
  const MannWhitneyResult separated = MannWhitneyU(high, low);
  EXPECT_DOUBLE_EQ(separated.effect_size, 1.0);
  EXPECT_GT(separated.p_value, 0.0);
  EXPECT_LT(separated.p_value, 1e-6);
}

TEST(KruskalWallis, MatchesScipyWithTiesAndUnequalSizes) {
  // scipy.stats.kruskal([0.31,0.45,0.45,0.52,0.60,0.71,0.33], [0.48,0.55,0.61,0.61,0.70],
  //                     [0.20,0.25,0.45,0.30]) -> (8.29428571428572, 0.015809522080692577)
  const KruskalWallisResult r = KruskalWallis(
      {{0.31, 0.45, 0.45, 0.52, 0.60, 0.71, 0.33}, {0.48, 0.55, 0.61, 0.61, 0.70}, {0.20, 0.25, 0.45, 0.30}});
  EXPECT_EQ(r.df, 2);
  EXPECT_NEAR(r.h, 8.29428571428572, 1e-12);
  EXPECT_NEAR(r.p_value, 0.015809522080692577, 1e-14);
}

TEST(KruskalWallis, MatchesScipyOnCappedRecoveryTimes) {
  // scipy.stats.kruskal(kRecoveryA, kRecoveryB, [10000]*20)
  //   -> (8.818754680646194, 0.012162749226127827)
  const KruskalWallisResult r = KruskalWallis({kRecoveryA, kRecoveryB, std::vector<double>(20, 10000.0)});
  EXPECT_NEAR(r.h, 8.818754680646194, 1e-11);
  EXPECT_NEAR(r.p_value, 0.012162749226127827, 1e-13);
}

TEST(KruskalWallis, DegenerateGroups) {
  const KruskalWallisResult tied = KruskalWallis({{1, 1}, {1, 1, 1}});
  EXPECT_EQ(tied.h, 0.0);
  EXPECT_EQ(tied.p_value, 1.0);
  const KruskalWallisResult one = KruskalWallis({{1, 2}, {}});
  EXPECT_EQ(one.df, 0);
  EXPECT_TRUE(std::isnan(one.p_value));
  // Empty groups are left out: same as the test without them.
  const KruskalWallisResult with_empty = KruskalWallis({{1, 2, 3}, {}, {4, 5, 6}});
  const KruskalWallisResult without = KruskalWallis({{1, 2, 3}, {4, 5, 6}});
  EXPECT_EQ(with_empty.df, 1);
  EXPECT_DOUBLE_EQ(with_empty.h, without.h);
  EXPECT_DOUBLE_EQ(with_empty.p_value, without.p_value);
}

}  // namespace
}  // namespace evosig::analysis
