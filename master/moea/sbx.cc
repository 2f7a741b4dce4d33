#include "master/moea/sbx.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace evosig::moea {
namespace {

double SpreadFactor(double beta, double eta, double u) {
  const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
  if (u <= 1.0 / alpha) return std::pow(u * alpha, 1.0 / (eta + 1.0));
  return std::pow(1.0 / (2.0 - u * alpha), 1.0 / (eta + 1.0));
}

}  // namespace

std::pair<double, double> SbxChildren(double y1, double y2, double lo, double hi, double eta, double u) {
  const double spread = y2 - y1;
  const double beta_low = 1.0 + 2.0 * (y1 - lo) / spread;
  const double c1 = 0.5 * ((y1 + y2) - SpreadFactor(beta_low, eta, u) * spread);
  const double beta_high = 1.0 + 2.0 * (hi - y2) / spread;
  const double c2 = 0.5 * ((y1 + y2) + SpreadFactor(beta_high, eta, u) * spread);
  return {c1, c2};
}

void SbxCrossGene(double& a, double& b, double lo, double hi, double eta, SbxEqualGenes equal_genes, random::Rng& rng) {
  const double y1 = std::min(a, b);
  const double y2 = std::max(a, b);
  if (equal_genes == SbxEqualGenes::kZero || equal_genes == SbxEqualGenes::kHalf) {
    if (y2 - y1 <= std::numeric_limits<float>::epsilon()) {
      a = b = equal_genes == SbxEqualGenes::kHalf ? 0.5 : 0.0;  // the fresh child's gene, never written
      return;
    }
  } else if (y2 - y1 <= kSbxEqualTolerance) {
    return;
  }
  auto [c1, c2] = SbxChildren(y1, y2, lo, hi, eta, rng.Uniform01());
  c1 = std::clamp(c1, lo, hi);
  c2 = std::clamp(c2, lo, hi);
  if (rng.Below(2) == 0) {
    a = c1;
    b = c2;
  } else {
    a = c2;
    b = c1;
  }
}

}  // namespace evosig::moea
