// Variation of a vector of real genes on [lower, upper]: SBX crossover and per-gene polynomial
// mutation. Used by the Direct encoding (protocol §4) and by the ZDT/DTLZ benchmark runs.
#pragma once

#include <span>

#include "common/random/rng.h"
#include "master/moea/polynomial_mutation.h"
#include "master/moea/sbx.h"

namespace evosig::moea {

struct RealVariationSettings {
  double lower = 0.0;
  double upper = 1.0;
  // Mutation: each gene independently with this probability (times the intensity, capped at 1).
  double mutation_probability = 0.1;
  double mutation_eta = 10.0;
  PolynomialForm mutation_form = PolynomialForm::kSimple;
  // Crossover: a pair of parents is crossed with this probability, otherwise copied.
  double crossover_probability = 0.1;
  double crossover_eta = 10.0;
  // Given a crossed pair, each gene is crossed with this probability. sferes2's EvoFloat crosses
  // every gene (1.0, the protocol default); Deb's NSGA-II code and DEAP use 0.5.
  double crossover_gene_probability = 1.0;
  // The generic operators are the textbook ones; the hexapod presets choose the 2014 sferes2 SBX.
  SbxEqualGenes equal_genes = SbxEqualGenes::kInherit;
  IntensityReading intensity_reading = IntensityReading::kScalesStep;
};

// Probability p scaled by intensity k and capped at 1 (protocol §4).
double ScaledProbability(double p, double intensity);

// Turns a and b (copies of the parents, equal lengths) into the two children.
void CrossRealGenes(std::span<double> a, std::span<double> b, const RealVariationSettings& settings, random::Rng& rng);

void MutateRealGenes(std::span<double> genes, const RealVariationSettings& settings, double intensity,
                     random::Rng& rng);

}  // namespace evosig::moea
