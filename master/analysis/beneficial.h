// Beneficial mutations (protocol §7, the paper's Fig. 6 and S1): mutants that are viable (f1 > -1,
// strict: f1 > -0.5) and produce a diverse gait (f2 > 0.5).
#pragma once

#include <cstddef>

namespace evosig::analysis {

inline constexpr double kViablePerformanceChange = -1.0;        // f1 < -1: lethal
inline constexpr double kStrictViablePerformanceChange = -0.5;  // at most 50 % loss
inline constexpr double kDiverseGait = 0.5;                     // f2 > 0.5

// Dead mutants (torso or legs touched, protocol §1.4) are never beneficial, whatever their f1: in
// evolution they would score -10000 and leave no offspring. They still count as mutants.
bool IsBeneficial(double f1, double f2, bool dead);
bool IsStrictlyBeneficial(double f1, double f2, bool dead);

struct BeneficialCounts {
  std::size_t mutants = 0;  // all mutants, dead ones included (the denominator)
  std::size_t dead = 0;
  std::size_t beneficial = 0;
  std::size_t strictly_beneficial = 0;

  void Add(double f1, double f2, bool dead);
  double Proportion() const;        // beneficial / mutants; NaN without mutants
  double StrictProportion() const;  // strictly_beneficial / mutants
};

}  // namespace evosig::analysis
