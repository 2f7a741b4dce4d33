#include "master/moea/real_vector_variation.h"

namespace evosig::moea {

std::vector<double> RealVectorVariation::Random(random::Rng& rng) const {
  std::vector<double> genes(genes_);
  for (double& g : genes) g = rng.Uniform(settings_.lower, settings_.upper);
  return genes;
}

std::pair<std::vector<double>, std::vector<double>> RealVectorVariation::Cross(const std::vector<double>& a,
                                                                               const std::vector<double>& b,
                                                                               random::Rng& rng) const {
  std::pair<std::vector<double>, std::vector<double>> children{a, b};
  CrossRealGenes(children.first, children.second, settings_, rng);
  return children;
}

void RealVectorVariation::Mutate(std::vector<double>& genome, random::Rng& rng) const {
  MutateRealGenes(genome, settings_, 1.0, rng);
}

}  // namespace evosig::moea
