#include "master/analysis/descriptive.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace evosig::analysis {
namespace {

double QuantileOfSorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = static_cast<double>(sorted.size() - 1) * q;
  const double below = std::floor(h);
  const auto lower = static_cast<std::size_t>(below);
  const std::size_t upper = std::min(lower + 1, sorted.size() - 1);
  const double t = h - below;
  const double a = sorted[lower];
  const double b = sorted[upper];
  const double diff = b - a;
  // numpy's _lerp: interpolate from the nearer end (keeps monotonicity and matches numpy exactly).
  return t >= 0.5 ? b - diff * (1.0 - t) : a + diff * t;
}

std::vector<double> Sorted(std::span<const double> values) {
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

}  // namespace

double Quantile(std::span<const double> values, double q) { return QuantileOfSorted(Sorted(values), q); }

double Median(std::span<const double> values) { return Quantile(values, 0.5); }

Summary Summarize(std::span<const double> values) {
  const std::vector<double> sorted = Sorted(values);
  Summary s;
  s.n = sorted.size();
  s.median = QuantileOfSorted(sorted, 0.5);
  s.q1 = QuantileOfSorted(sorted, 0.25);
  s.q3 = QuantileOfSorted(sorted, 0.75);
  s.iqr = s.q3 - s.q1;
  return s;
}

}  // namespace evosig::analysis
