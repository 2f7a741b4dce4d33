// Variation<std::vector<double>> for real-coded problems (the ZDT/DTLZ validation runs).
#pragma once

#include <cstddef>
#include <vector>

#include "master/moea/real_variation.h"
#include "master/moea/variation.h"

namespace evosig::moea {

class RealVectorVariation final : public Variation<std::vector<double>> {
 public:
  RealVectorVariation(std::size_t genes, RealVariationSettings settings) : genes_(genes), settings_(settings) {}
  // Genes uniform in [lower, upper).
  std::vector<double> Random(random::Rng& rng) const override;
  std::pair<std::vector<double>, std::vector<double>> Cross(const std::vector<double>& a, const std::vector<double>& b,
                                                            random::Rng& rng) const override;
  void Mutate(std::vector<double>& genome, random::Rng& rng) const override;

 private:
  std::size_t genes_;
  RealVariationSettings settings_;
};

}  // namespace evosig::moea
