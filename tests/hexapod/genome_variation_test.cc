#include "master/hexapod/genome_variation.h"

#include <gtest/gtest.h>

#include "common/genome/random_genome.h"
#include "common/genome/validate.h"

namespace evosig::hexapod {
namespace {

TEST(GenomeVariation, CppnCrossoverCopiesTheParents) {
  random::Rng rng(1);
  const v1::Genome a = genome::RandomGenome(v1::ENCODING_SUPG, rng), b = genome::RandomGenome(v1::ENCODING_SUPG, rng);
  for (int i = 0; i < 50; ++i) {
    const auto [c1, c2] = CrossGenomes(a, b, {}, rng);
    EXPECT_EQ(c1.SerializeAsString(), a.SerializeAsString());
    EXPECT_EQ(c2.SerializeAsString(), b.SerializeAsString());
  }
}

TEST(GenomeVariation, DirectCrossoverWithPairProbability) {
  random::Rng rng(2);
  GenomeVariationSettings settings;  // p_c = 0.1
  const v1::Genome a = genome::RandomGenome(v1::ENCODING_DIRECT, rng),
                   b = genome::RandomGenome(v1::ENCODING_DIRECT, rng);
  int crossed = 0;
  for (int i = 0; i < 10000; ++i) {
    const auto [c1, c2] = CrossGenomes(a, b, settings, rng);
    genome::ValidateGenome(c1);
    genome::ValidateGenome(c2);
    crossed += c1.SerializeAsString() != a.SerializeAsString();
  }
  EXPECT_NEAR(crossed / 10000.0, 0.1, 0.015);
}

TEST(GenomeVariation, MutationKeepsEveryEncodingValid) {
  random::Rng rng(3);
  for (v1::Encoding e :
       {v1::ENCODING_DIRECT, v1::ENCODING_CPG, v1::ENCODING_CPG_FB, v1::ENCODING_ANN, v1::ENCODING_SUPG}) {
    GenomeVariation variation(e, {}, 4.0);
    v1::Genome genome = variation.Random(rng);
    bool changed = false;
    for (int i = 0; i < 500; ++i) {
      const std::string before = genome.SerializeAsString();
      variation.Mutate(genome, rng);
      changed |= genome.SerializeAsString() != before;
      ASSERT_NO_THROW(genome::ValidateGenome(genome));
    }
    EXPECT_TRUE(changed);
  }
}

TEST(GenomeVariation, MixedEncodingsCannotBeCrossed) {
  random::Rng rng(4);
  EXPECT_THROW(CrossGenomes(genome::RandomGenome(v1::ENCODING_DIRECT, rng), genome::RandomGenome(v1::ENCODING_CPG, rng),
                            {}, rng),
               std::invalid_argument);
}

}  // namespace
}  // namespace evosig::hexapod
