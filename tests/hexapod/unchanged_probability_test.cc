// The closed form of master/hexapod/unchanged_probability.h against evosig's own operators: the share
// of mutants that one call of MutateGenome leaves byte-identical, sampled, must lie within sampling
// error of the predicted probability (and the issue-21 short form agrees with the full one).
#include "master/hexapod/unchanged_probability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "common/genome/encoding.h"
#include "common/genome/genome_identity.h"
#include "common/genome/random_genome.h"
#include "master/hexapod/genome_variation.h"

namespace evosig::hexapod {
namespace {

// Share of `draws` mutants equal to `genome` and its binomial standard error at the predicted p.
struct Sampled {
  double share = 0, sigma = 0;
};
Sampled SampleUnchanged(const v1::Genome& genome, const GenomeVariationSettings& settings, double k, int draws,
                        double predicted, std::uint64_t seed) {
  random::Rng rng(seed);
  int unchanged = 0;
  for (int i = 0; i < draws; ++i) {
    v1::Genome mutant = genome;
    MutateGenome(mutant, settings, k, rng);
    unchanged += genome::SameGenome(mutant, genome);
  }
  return {static_cast<double>(unchanged) / draws, std::sqrt(predicted * (1 - predicted) / draws)};
}

// A CPPN grown by `steps` mutations from a random one with an operator biased to grow (the default one
// shrinks a CPPN without selection) and to push weights to the bounds: hidden neurons, parallel edges,
// weights at +-2.
v1::Genome Grown(v1::Encoding encoding, int steps, std::uint64_t seed) {
  random::Rng rng(seed);
  v1::Genome genome = genome::RandomGenome(encoding, rng);
  GenomeVariationSettings growing;
  growing.cppn.weight_probability = 0.5;
  growing.cppn.add_connection_probability = 0.6;
  growing.cppn.add_neuron_probability = 0.3;
  growing.cppn.delete_connection_probability = growing.cppn.delete_neuron_probability = 0.0;
  for (int i = 0; i < steps; ++i) MutateGenome(genome, growing, 1.0, rng);
  return genome;
}

int WeightsAtBound(const v1::Genome& g) {
  int n = 0;
  for (const auto& c : g.cppn().connections())
    n += c.weight() <= genome::kCppnWeightMin || c.weight() >= genome::kCppnWeightMax;
  return n;
}

// The issue's form: 0.9^E (1 - 0.01 (1 - 1/n_af))^N 0.95 0.9 0.95 (0.99 with hidden neurons), no weight at a bound.
double IssueForm(const v1::Genome& g) {
  const int n_af = static_cast<int>(genome::TraitsOf(g.encoding()).activations.size());
  int non_input = 0, hidden = 0;
  for (const auto& n : g.cppn().neurons()) {
    non_input += n.role() != v1::NEURON_ROLE_INPUT;
    hidden += n.role() == v1::NEURON_ROLE_HIDDEN;
  }
  return std::pow(0.9, g.cppn().connections_size()) * std::pow(1 - 0.01 * (1 - 1.0 / n_af), non_input) * 0.95 * 0.9 *
         0.95 * (hidden ? 0.99 : 1.0);
}

// 20,000 mutants per genome and intensity; a 4-sigma band (a false failure once in ~16,000 runs,
// but the seeds are fixed, so the test is deterministic).
constexpr int kDraws = 20000;

TEST(UnchangedProbability, MatchesEvosigsCppnOperatorWithinSamplingError) {
  const GenomeVariationSettings settings;
  int checked = 0;
  for (v1::Encoding encoding : {v1::ENCODING_CPG, v1::ENCODING_CPG_FB, v1::ENCODING_ANN, v1::ENCODING_SUPG})
    for (int steps : {0, 6, 20}) {
      const v1::Genome genome = Grown(encoding, steps, 17 + steps + encoding);
      for (double k : {0.25, 1.0, 4.0}) {
        const double predicted = UnchangedProbability(genome, settings, k);
        const Sampled s = SampleUnchanged(genome, settings, k, kDraws, predicted, 1000 + checked);
        std::printf("%-7s E=%-3d N=%-3d at bound %-2d k=%-4g predicted %.4f measured %.4f (sigma %.4f)\n",
                    std::string(genome::EncodingName(encoding)).c_str(), genome.cppn().connections_size(),
                    genome.cppn().neurons_size(), WeightsAtBound(genome), k, predicted, s.share, s.sigma);
        EXPECT_NEAR(s.share, predicted, 4 * s.sigma + 1e-12)
            << genome::EncodingName(encoding) << " after " << steps << " mutations, k = " << k
            << ": E = " << genome.cppn().connections_size() << ", neurons = " << genome.cppn().neurons_size()
            << ", weights at a bound = " << WeightsAtBound(genome);
        ++checked;
      }
    }
  EXPECT_EQ(checked, 36);
}

TEST(UnchangedProbability, IssueFormAgreesWhenNoWeightSitsAtABound) {
  // A random CPPN has no weight at a bound and no hidden neuron; the full form differs from the short
  // one only by the add-then-delete term, 0.05 * 0.1 / (E + 1) of the structural factor.
  const GenomeVariationSettings settings;
  for (v1::Encoding encoding : {v1::ENCODING_CPG, v1::ENCODING_ANN, v1::ENCODING_SUPG}) {
    const v1::Genome genome = Grown(encoding, 0, 5);
    ASSERT_EQ(WeightsAtBound(genome), 0);
    const double full = UnchangedProbability(genome, settings, 1.0);
    const int e = genome.cppn().connections_size();
    EXPECT_NEAR(full, IssueForm(genome) / (0.95 * 0.9) * (0.95 * 0.9 + 0.05 * 0.1 / (e + 1)), 1e-12);
    EXPECT_NEAR(full, IssueForm(genome), 0.001 * full + 1e-6);
  }
}

TEST(UnchangedProbability, AWeightAtABoundChangesHalfAsOften) {
  // One connection pinned at +2: its factor is 1 - 0.1 k / 2 instead of 1 - 0.1 k; sampled to confirm.
  const GenomeVariationSettings settings;
  v1::Genome genome = Grown(v1::ENCODING_SUPG, 0, 8);
  const double interior = UnchangedProbability(genome, settings, 1.0);
  genome.mutable_cppn()->mutable_connections(0)->set_weight(genome::kCppnWeightMax);
  const double pinned = UnchangedProbability(genome, settings, 1.0);
  EXPECT_NEAR(pinned / interior, 0.95 / 0.9, 1e-12);
  const Sampled s = SampleUnchanged(genome, settings, 1.0, kDraws, pinned, 77);
  EXPECT_NEAR(s.share, pinned, 4 * s.sigma);
}

TEST(UnchangedProbability, MatchesTheDirectOperator) {
  const GenomeVariationSettings settings;
  random::Rng rng(3);
  v1::Genome genome = genome::RandomGenome(v1::ENCODING_DIRECT, rng);
  genome.set_direct_genes(0, 0.0);  // two genes at a bound
  genome.set_direct_genes(5, 1.0);
  for (double k : {0.25, 1.0, 4.0}) {
    const double p = moea::ScaledProbability(0.1, k);
    const double predicted = UnchangedProbability(genome, settings, k);
    EXPECT_NEAR(predicted, std::pow(1 - p, 21) * std::pow(1 - p / 2, 2), 1e-12);
    const Sampled s = SampleUnchanged(genome, settings, k, kDraws, predicted, 40 + static_cast<int>(k * 4));
    EXPECT_NEAR(s.share, predicted, 4 * s.sigma + 1e-12) << "k = " << k;
  }
}

}  // namespace
}  // namespace evosig::hexapod
