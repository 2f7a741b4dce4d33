// Order statistics of a sample, as the report's "median ± IQR" tables use them.
#pragma once

#include <cstddef>
#include <span>

namespace evosig::analysis {

// Quantile q ∈ [0, 1] with linear interpolation between order statistics, exactly numpy's default
// (method='linear', R type 7): h = (n - 1) q, x[floor h] + (h - floor h)(x[floor h + 1] - x[floor h]),
// computed the way numpy's _lerp does (from the upper end when the fraction is ≥ 0.5) so results
// match numpy.quantile bit for bit. NaN for an empty sample. The input need not be sorted.
double Quantile(std::span<const double> values, double q);
double Median(std::span<const double> values);

struct Summary {
  std::size_t n = 0;
  double median = 0.0;
  double q1 = 0.0;   // 25 % quantile
  double q3 = 0.0;   // 75 % quantile
  double iqr = 0.0;  // q3 - q1
};

// All NaN except n when the sample is empty.
Summary Summarize(std::span<const double> values);

}  // namespace evosig::analysis
