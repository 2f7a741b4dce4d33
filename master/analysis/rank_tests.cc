#include "master/analysis/rank_tests.h"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <limits>
#include <numeric>

namespace evosig::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Ranking {
  std::vector<double> ranks;  // mid-ranks (1-based), in the order of the pooled input
  double tie_term = 0.0;      // Σ (t³ - t) over groups of tied values
};

Ranking MidRanks(const std::vector<double>& pooled) {
  std::vector<std::size_t> order(pooled.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return pooled[i] < pooled[j]; });
  Ranking r;
  r.ranks.assign(pooled.size(), 0.0);
  for (std::size_t start = 0; start < order.size();) {
    std::size_t end = start + 1;
    while (end < order.size() && pooled[order[end]] == pooled[order[start]]) ++end;
    // Positions start..end-1 hold ranks start+1..end; each tied value gets their mean.
    const double mid = 0.5 * static_cast<double>(start + 1 + end);
    for (std::size_t k = start; k < end; ++k) r.ranks[order[k]] = mid;
    const auto t = static_cast<double>(end - start);
    r.tie_term += t * t * t - t;
    start = end;
  }
  return r;
}

}  // namespace

MannWhitneyResult MannWhitneyU(std::span<const double> a, std::span<const double> b, bool continuity_correction) {
  MannWhitneyResult result;
  result.n_a = a.size();
  result.n_b = b.size();
  if (a.empty() || b.empty()) {
    result.u = result.p_value = result.effect_size = kNaN;
    return result;
  }
  std::vector<double> pooled(a.begin(), a.end());
  pooled.insert(pooled.end(), b.begin(), b.end());
  const Ranking ranking = MidRanks(pooled);
  const double rank_sum_a =
      std::accumulate(ranking.ranks.begin(), ranking.ranks.begin() + static_cast<long>(a.size()), 0.0);
  const auto n1 = static_cast<double>(a.size());
  const auto n2 = static_cast<double>(b.size());
  const double n = n1 + n2;
  result.u = rank_sum_a - n1 * (n1 + 1.0) / 2.0;
  result.effect_size = result.u / (n1 * n2);

  const double u_max = std::max(result.u, n1 * n2 - result.u);
  const double sigma = std::sqrt(n1 * n2 / 12.0 * ((n + 1.0) - ranking.tie_term / (n * (n - 1.0))));
  if (!(sigma > 0.0)) {
    result.p_value = 1.0;  // no variation at all: no evidence of a difference
    return result;
  }
  double numerator = u_max - n1 * n2 / 2.0;
  if (continuity_correction) numerator -= 0.5;
  const double z = numerator / sigma;
  const boost::math::normal standard_normal;
  result.p_value = std::clamp(2.0 * boost::math::cdf(boost::math::complement(standard_normal, z)), 0.0, 1.0);
  return result;
}

KruskalWallisResult KruskalWallis(const std::vector<std::vector<double>>& groups) {
  std::vector<const std::vector<double>*> present;
  for (const auto& g : groups)
    if (!g.empty()) present.push_back(&g);
  KruskalWallisResult result;
  result.df = static_cast<int>(present.size()) - 1;
  if (present.size() < 2) {
    result.h = result.p_value = kNaN;
    return result;
  }
  std::vector<double> pooled;
  for (const auto* g : present) pooled.insert(pooled.end(), g->begin(), g->end());
  const Ranking ranking = MidRanks(pooled);
  const auto n = static_cast<double>(pooled.size());
  const double tie_correction = 1.0 - ranking.tie_term / (n * n * n - n);
  if (!(tie_correction > 0.0)) {
    result.h = 0.0;
    result.p_value = 1.0;
    return result;
  }
  double sum = 0.0;
  std::size_t offset = 0;
  for (const auto* g : present) {
    const double rank_sum = std::accumulate(ranking.ranks.begin() + static_cast<long>(offset),
                                            ranking.ranks.begin() + static_cast<long>(offset + g->size()), 0.0);
    sum += rank_sum * rank_sum / static_cast<double>(g->size());
    offset += g->size();
  }
  result.h = (12.0 / (n * (n + 1.0)) * sum - 3.0 * (n + 1.0)) / tie_correction;
  const boost::math::chi_squared chi2(static_cast<double>(result.df));
  result.p_value = boost::math::cdf(boost::math::complement(chi2, std::max(result.h, 0.0)));
  return result;
}

}  // namespace evosig::analysis
