// Variation of the project's genomes (protocol §4): Direct genes by SBX and polynomial mutation, CPPNs
// by mutation only (their crossover copies the parents, as sferes2's gen::Hnn::cross).
#pragma once

#include <utility>

#include "master/hexapod/cppn_mutation.h"
#include "master/moea/real_variation.h"
#include "master/moea/variation.h"
#include "proto/genome.pb.h"

namespace evosig::hexapod {

struct GenomeVariationSettings {
  moea::RealVariationSettings direct;  // protocol §4 defaults: p_m 0.1, eta_m 10, p_c 0.1, eta_c 10, [0, 1]
  CppnMutationSettings cppn;
};

// The children of a and b (same encoding). Direct: SBX on the genes with the pair probability;
// CPPN: copies of a and b.
std::pair<v1::Genome, v1::Genome> CrossGenomes(const v1::Genome& a, const v1::Genome& b,
                                               const GenomeVariationSettings& settings, random::Rng& rng);

// One application of the mutation operator at intensity k (protocol §4; k = 1 during evolution).
void MutateGenome(v1::Genome& genome, const GenomeVariationSettings& settings, double intensity, random::Rng& rng);

// The Variation NSGA-II uses for one encoding: RandomGenome, CrossGenomes, MutateGenome at k.
class GenomeVariation final : public moea::Variation<v1::Genome> {
 public:
  GenomeVariation(v1::Encoding encoding, GenomeVariationSettings settings, double intensity = 1.0);
  v1::Genome Random(random::Rng& rng) const override;
  std::pair<v1::Genome, v1::Genome> Cross(const v1::Genome& a, const v1::Genome& b, random::Rng& rng) const override;
  void Mutate(v1::Genome& genome, random::Rng& rng) const override;

 private:
  v1::Encoding encoding_;
  GenomeVariationSettings settings_;
  double intensity_;
};

}  // namespace evosig::hexapod
