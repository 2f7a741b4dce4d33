// Polynomial mutation of one real gene (Deb & Agrawal), in the two forms in use:
// - kSimple: sferes2's EvoFloat form, the one the paper's code used (protocol §4):
//     delta = (2u)^(1/(eta+1)) - 1 if u < 0.5, else 1 - (2(1-u))^(1/(eta+1)),  delta in (-1, 1)
//   and x <- clip(x + k * delta * (hi - lo), lo, hi).
// - kBoundaryAware: Deb's revised form (NSGA-II C code, DEAP's mutPolynomialBounded), which shapes
//   delta by the distance to the bounds so the clip almost never triggers:
//     d1 = (x - lo)/(hi - lo), d2 = (hi - x)/(hi - lo), p = 1/(eta+1)
//     u < 0.5:  delta = (2u + (1 - 2u)(1 - d1)^(eta+1))^p - 1
//     else:     delta = 1 - (2(1-u) + 2(u - 0.5)(1 - d2)^(eta+1))^p
// k is the mutation intensity (1 in ordinary evolution). It has two readings (docs/fidelity.md):
// kScalesStep multiplies delta by k (the paper's "k times the step-size", the default);
// kDividesEta uses eta / k instead and leaves delta unscaled (the authors' files describe the
// perturbation as "of the order O(1/eta_m)").
#pragma once

#include "common/random/rng.h"

namespace evosig::moea {

enum class PolynomialForm { kSimple, kBoundaryAware };
enum class IntensityReading { kScalesStep, kDividesEta };

// delta for a uniform draw u in [0, 1), before scaling by k and (hi - lo).
double PolynomialDelta(double u, double eta);
double BoundaryAwarePolynomialDelta(double x, double lo, double hi, double u, double eta);

// Draws u from rng and returns the mutated x (one draw, whichever the form).
double PolynomialMutate(double x, double lo, double hi, double eta, PolynomialForm form, double intensity,
                        random::Rng& rng, IntensityReading reading = IntensityReading::kScalesStep);

}  // namespace evosig::moea
