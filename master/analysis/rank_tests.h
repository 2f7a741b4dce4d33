// Rank-based tests of protocol §8, as scipy.stats computes them (normal / chi-squared approximations,
// tie-corrected). Ranks are mid-ranks for ties.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace evosig::analysis {

struct MannWhitneyResult {
  std::size_t n_a = 0;
  std::size_t n_b = 0;
  double u = 0.0;            // U of sample a: R_a - n_a(n_a + 1)/2 (scipy's statistic)
  double p_value = 0.0;      // two-sided
  double effect_size = 0.0;  // U / (n_a n_b): P(a > b) + P(a = b)/2, as the paper's tables
};

// Two-sided Mann–Whitney U with the normal approximation and tie correction:
// z = (max(U_a, U_b) - n_a n_b/2 - c) / σ, σ² = n_a n_b/12 · ((N + 1) - Σ(t³ - t)/(N(N - 1))),
// p = 2·(1 - Φ(z)) clipped to [0, 1]; c = 0.5 with `continuity_correction` (the default, as
// scipy's use_continuity=True and Matlab's ranksum, which the paper used), else 0.
// Equals scipy.stats.mannwhitneyu(a, b, alternative='two-sided', method='asymptotic').
// Edge cases (scipy gives NaN): every value tied (σ = 0) → p = 1; an empty sample → U, p and
// effect size NaN.
MannWhitneyResult MannWhitneyU(std::span<const double> a, std::span<const double> b, bool continuity_correction = true);

struct KruskalWallisResult {
  double h = 0.0;        // tie-corrected H
  int df = 0;            // non-empty groups - 1
  double p_value = 0.0;  // P(χ²_df ≥ H)
};

// Kruskal–Wallis H across groups: H = (12/(N(N+1)) Σ R_i²/n_i - 3(N+1)) / (1 - Σ(t³-t)/(N³-N)),
// p from χ² with k - 1 degrees of freedom; equals scipy.stats.kruskal(*groups).
// Empty groups are left out (scipy would fail). Fewer than two non-empty groups → H and p NaN;
// every value tied (scipy raises) → H = 0, p = 1.
KruskalWallisResult KruskalWallis(const std::vector<std::vector<double>>& groups);

}  // namespace evosig::analysis
