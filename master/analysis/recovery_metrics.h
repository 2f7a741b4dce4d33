// Damage-recovery summaries of protocol §7 from one run's per-generation proportion series (the best
// forward displacement with |δ| ≤ 1° on the damaged robot divided by the intact champion's).
#pragma once

#include <span>

namespace evosig::analysis {

struct RecoveryPoint {
  int generation = 0;  // 0 = the initial population of mutants
  double proportion = 0.0;
};

// The first generation whose proportion is ≥ threshold (0.85 in the paper), or `never_reached`
// (G_d, the paper's "upper limit of 10,000 generations") when no point reaches it. The series must
// be in ascending generation order (std::invalid_argument otherwise); NaN proportions never count.
int GenerationsToThreshold(std::span<const RecoveryPoint> series, double threshold, int never_reached);

// The proportion at the last generation of the series; NaN for an empty series.
double FinalProportion(std::span<const RecoveryPoint> series);

}  // namespace evosig::analysis
