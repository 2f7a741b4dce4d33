#include "master/moea/real_variation.h"

#include <algorithm>
#include <stdexcept>

#include "master/moea/sbx.h"

namespace evosig::moea {

double ScaledProbability(double p, double intensity) { return std::min(1.0, p * intensity); }

void CrossRealGenes(std::span<double> a, std::span<double> b, const RealVariationSettings& settings, random::Rng& rng) {
  if (a.size() != b.size()) throw std::invalid_argument("crossover of genomes of different lengths");
  if (!rng.Bernoulli(settings.crossover_probability)) return;
  for (std::size_t i = 0; i < a.size(); ++i) {
    // With probability 1 no draw is needed; skipping it keeps sferes2's one-draw-per-gene budget.
    if (settings.crossover_gene_probability < 1.0 && !rng.Bernoulli(settings.crossover_gene_probability)) continue;
    SbxCrossGene(a[i], b[i], settings.lower, settings.upper, settings.crossover_eta, settings.equal_genes, rng);
  }
}

void MutateRealGenes(std::span<double> genes, const RealVariationSettings& settings, double intensity,
                     random::Rng& rng) {
  const double p = ScaledProbability(settings.mutation_probability, intensity);
  for (double& gene : genes)
    if (rng.Bernoulli(p))
      gene = PolynomialMutate(gene, settings.lower, settings.upper, settings.mutation_eta, settings.mutation_form,
                              intensity, rng, settings.intensity_reading);
}

}  // namespace evosig::moea
