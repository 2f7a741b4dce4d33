#include "master/hexapod/genome_variation.h"

#include <span>
#include <stdexcept>

#include "common/genome/encoding.h"
#include "common/genome/random_genome.h"

namespace evosig::hexapod {
namespace {

std::span<double> Genes(v1::Genome& genome) {
  return {genome.mutable_direct_genes()->mutable_data(), static_cast<std::size_t>(genome.direct_genes_size())};
}

}  // namespace

std::pair<v1::Genome, v1::Genome> CrossGenomes(const v1::Genome& a, const v1::Genome& b,
                                               const GenomeVariationSettings& settings, random::Rng& rng) {
  if (a.encoding() != b.encoding()) throw std::invalid_argument("crossover of two encodings");
  std::pair<v1::Genome, v1::Genome> children{a, b};
  if (!genome::TraitsOf(a.encoding()).uses_cppn)
    moea::CrossRealGenes(Genes(children.first), Genes(children.second), settings.direct, rng);
  return children;
}

void MutateGenome(v1::Genome& genome, const GenomeVariationSettings& settings, double intensity, random::Rng& rng) {
  if (genome::TraitsOf(genome.encoding()).uses_cppn)
    MutateCppn(genome, settings.cppn, intensity, rng);
  else
    moea::MutateRealGenes(Genes(genome), settings.direct, intensity, rng);
}

GenomeVariation::GenomeVariation(v1::Encoding encoding, GenomeVariationSettings settings, double intensity)
    : encoding_(encoding), settings_(settings), intensity_(intensity) {
  genome::TraitsOf(encoding);  // throws for an unknown encoding
}

v1::Genome GenomeVariation::Random(random::Rng& rng) const { return genome::RandomGenome(encoding_, rng); }

std::pair<v1::Genome, v1::Genome> GenomeVariation::Cross(const v1::Genome& a, const v1::Genome& b,
                                                         random::Rng& rng) const {
  return CrossGenomes(a, b, settings_, rng);
}

void GenomeVariation::Mutate(v1::Genome& genome, random::Rng& rng) const {
  MutateGenome(genome, settings_, intensity_, rng);
}

}  // namespace evosig::hexapod
