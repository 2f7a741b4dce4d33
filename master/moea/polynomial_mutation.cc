#include "master/moea/polynomial_mutation.h"

#include <algorithm>
#include <cmath>

namespace evosig::moea {

double PolynomialDelta(double u, double eta) {
  const double power = 1.0 / (eta + 1.0);
  if (u < 0.5) return std::pow(2.0 * u, power) - 1.0;
  return 1.0 - std::pow(2.0 * (1.0 - u), power);
}

double BoundaryAwarePolynomialDelta(double x, double lo, double hi, double u, double eta) {
  const double d1 = (x - lo) / (hi - lo);
  const double d2 = (hi - x) / (hi - lo);
  const double power = 1.0 / (eta + 1.0);
  if (u < 0.5) {
    const double value = 2.0 * u + (1.0 - 2.0 * u) * std::pow(1.0 - d1, eta + 1.0);
    return std::pow(value, power) - 1.0;
  }
  const double value = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(1.0 - d2, eta + 1.0);
  return 1.0 - std::pow(value, power);
}

double PolynomialMutate(double x, double lo, double hi, double eta, PolynomialForm form, double intensity,
                        random::Rng& rng, IntensityReading reading) {
  const bool divides_eta = reading == IntensityReading::kDividesEta;
  const double effective_eta = divides_eta ? eta / intensity : eta;
  const double step_scale = divides_eta ? 1.0 : intensity;
  const double u = rng.Uniform01();
  const double delta = form == PolynomialForm::kSimple ? PolynomialDelta(u, effective_eta)
                                                       : BoundaryAwarePolynomialDelta(x, lo, hi, u, effective_eta);
  return std::clamp(x + step_scale * delta * (hi - lo), lo, hi);
}

}  // namespace evosig::moea
