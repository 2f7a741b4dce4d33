#include "master/analysis/recovery_metrics.h"

#include <limits>
#include <stdexcept>

namespace evosig::analysis {

int GenerationsToThreshold(std::span<const RecoveryPoint> series, double threshold, int never_reached) {
  for (std::size_t i = 1; i < series.size(); ++i)
    if (series[i].generation <= series[i - 1].generation)
      throw std::invalid_argument("GenerationsToThreshold: generations not ascending");
  for (const RecoveryPoint& point : series)
    if (point.proportion >= threshold) return point.generation;
  return never_reached;
}

double FinalProportion(std::span<const RecoveryPoint> series) {
  return series.empty() ? std::numeric_limits<double>::quiet_NaN() : series.back().proportion;
}

}  // namespace evosig::analysis
