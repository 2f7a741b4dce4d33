#include "master/analysis/beneficial.h"

#include <limits>

namespace evosig::analysis {

bool IsBeneficial(double f1, double f2, bool dead) {
  return !dead && f1 > kViablePerformanceChange && f2 > kDiverseGait;
}

bool IsStrictlyBeneficial(double f1, double f2, bool dead) {
  return !dead && f1 > kStrictViablePerformanceChange && f2 > kDiverseGait;
}

void BeneficialCounts::Add(double f1, double f2, bool is_dead) {
  ++mutants;
  if (is_dead) ++dead;
  if (IsBeneficial(f1, f2, is_dead)) ++beneficial;
  if (IsStrictlyBeneficial(f1, f2, is_dead)) ++strictly_beneficial;
}

double BeneficialCounts::Proportion() const {
  if (mutants == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(beneficial) / static_cast<double>(mutants);
}

double BeneficialCounts::StrictProportion() const {
  if (mutants == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(strictly_beneficial) / static_cast<double>(mutants);
}

}  // namespace evosig::analysis
