// Simulated binary crossover of two real genes on [lo, hi], the bounded textbook form (Deb 2001
// p. 113; sferes2's cross_over_sbx after its 2018 fix; DEAP's cxSimulatedBinaryBounded):
//   y1 = min, y2 = max of the parents' genes; if y2 - y1 <= kSbxEqualTolerance both children
//   inherit the parents' genes unchanged (SbxEqualGenes::kInherit), or, as the 2014 sferes2 of the
//   paper's era did (kHalf: its children were fresh genomes, whose genes gen::Float's constructor
//   fills with 0.5f, and the equal-gene branch wrote nothing into them), both get 0.5 when
//   |y2 - y1| <= FLT_EPSILON (docs/fidelity.md; kZero: 0 instead, evosig's earlier reading of that
//   code, which took the fresh genes for zeros). Otherwise, for
//   one u in [0, 1):
//     beta = 1 + 2 (y1 - lo)/(y2 - y1), alpha = 2 - beta^-(eta+1),
//     beta_q = (u alpha)^(1/(eta+1)) if u <= 1/alpha else (1/(2 - u alpha))^(1/(eta+1)),
//     c1 = 0.5 ((y1 + y2) - beta_q (y2 - y1));
//   the same with beta = 1 + 2 (hi - y2)/(y2 - y1) gives c2 = 0.5 ((y1 + y2) + beta_q (y2 - y1));
//   both are clipped to [lo, hi] and a coin decides which child gets c1.
#pragma once

#include <utility>

#include "common/random/rng.h"

namespace evosig::moea {

inline constexpr double kSbxEqualTolerance = 1e-14;

enum class SbxEqualGenes { kInherit, kZero, kHalf };

// The (c1, c2) pair for a given u, before clipping and the coin; requires y1 < y2.
std::pair<double, double> SbxChildren(double y1, double y2, double lo, double hi, double eta, double u);

// Crosses gene a of one parent with gene b of the other, in place (a, b become the children).
void SbxCrossGene(double& a, double& b, double lo, double hi, double eta, SbxEqualGenes equal_genes, random::Rng& rng);

}  // namespace evosig::moea
