#include "master/hexapod/cppn_mutation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "common/genome/encoding.h"
#include "common/genome/random_genome.h"
#include "common/genome/validate.h"

namespace evosig::hexapod {
namespace {

CppnMutationSettings Only(double CppnMutationSettings::*field) {
  CppnMutationSettings s;
  s.weight_probability = s.activation_probability = s.add_connection_probability = s.delete_connection_probability =
      s.add_neuron_probability = s.delete_neuron_probability = 0.0;
  s.*field = 1.0;
  return s;
}

bool HasDuplicateEdge(const v1::Cppn& cppn) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (const auto& c : cppn.connections())
    if (!seen.emplace(c.source(), c.target()).second) return true;
  return false;
}

int HiddenCount(const v1::Cppn& cppn) {
  int n = 0;
  for (const auto& neuron : cppn.neurons()) n += neuron.role() == v1::NEURON_ROLE_HIDDEN;
  return n;
}

TEST(CppnMutation, HundredThousandMutationsStayValid) {
  random::Rng rng(2015);
  const CppnMutationSettings settings;
  const v1::Encoding encodings[] = {v1::ENCODING_CPG, v1::ENCODING_CPG_FB, v1::ENCODING_ANN, v1::ENCODING_SUPG};
  const double intensities[] = {0.25, 1.0, 4.0};
  int mutations = 0, max_hidden = 0;
  // 100 lineages of 1000 successive mutations, cycling encodings and intensities.
  for (int lineage = 0; lineage < 100; ++lineage) {
    const v1::Encoding encoding = encodings[lineage % 4];
    const double k = intensities[lineage % 3];
    v1::Genome genome = genome::RandomGenome(encoding, rng);
    for (int step = 0; step < 1000; ++step, ++mutations) {
      MutateCppn(genome, settings, k, rng);
      ASSERT_NO_THROW(genome::ValidateGenome(genome)) << "lineage " << lineage << " step " << step;
    }
    max_hidden = std::max(max_hidden, HiddenCount(genome.cppn()));
  }
  EXPECT_EQ(mutations, 100000);
  EXPECT_GT(max_hidden, 10);  // the structural operators did grow networks
}

TEST(CppnMutation, RespectsSizeLimits) {
  random::Rng rng(9);
  CppnMutationSettings settings;
  settings.max_neurons = 12;
  settings.max_connections = 16;
  v1::Genome genome = genome::RandomGenome(v1::ENCODING_SUPG, rng);  // 6 neurons, 8 connections
  for (int step = 0; step < 5000; ++step) {
    MutateCppn(genome, settings, 4.0, rng);
    ASSERT_LE(genome.cppn().neurons_size(), 12);
    ASSERT_LE(genome.cppn().connections_size(), 16);
    genome::ValidateGenome(genome);
  }
}

TEST(CppnMutation, AddNeuronSplitsAConnectionKeepingItsWeight) {
  random::Rng rng(1);
  v1::Genome genome = genome::RandomGenome(v1::ENCODING_CPG, rng);
  const v1::Genome before = genome;
  MutateCppn(genome, Only(&CppnMutationSettings::add_neuron_probability), 1.0, rng);
  const v1::Cppn& cppn = genome.cppn();
  ASSERT_EQ(cppn.neurons_size(), before.cppn().neurons_size() + 1);
  ASSERT_EQ(cppn.connections_size(), before.cppn().connections_size() + 1);
  const v1::Neuron& added = cppn.neurons(cppn.neurons_size() - 1);
  EXPECT_EQ(added.role(), v1::NEURON_ROLE_HIDDEN);
  EXPECT_EQ(added.id(), before.cppn().next_neuron_id());
  EXPECT_EQ(cppn.next_neuron_id(), before.cppn().next_neuron_id() + 1);
  const v1::Connection& in = cppn.connections(cppn.connections_size() - 2);
  const v1::Connection& out = cppn.connections(cppn.connections_size() - 1);
  EXPECT_EQ(in.target(), added.id());
  EXPECT_EQ(out.source(), added.id());
  EXPECT_EQ(in.weight(), out.weight());
  // The split edge is gone and carried that weight.
  bool found = false;
  for (const auto& c : before.cppn().connections())
    if (c.source() == in.source() && c.target() == out.target()) {
      found = true;
      EXPECT_EQ(c.weight(), in.weight());
    }
  EXPECT_TRUE(found);
  for (const auto& c : cppn.connections()) EXPECT_FALSE(c.source() == in.source() && c.target() == out.target());
  genome::ValidateGenome(genome);
}

TEST(CppnMutation, DeleteNeuronRemovesItsEdges) {
  random::Rng rng(2);
  v1::Genome genome = genome::RandomGenome(v1::ENCODING_ANN, rng);
  MutateCppn(genome, Only(&CppnMutationSettings::add_neuron_probability), 1.0, rng);
  const std::uint32_t hidden = genome.cppn().neurons(genome.cppn().neurons_size() - 1).id();
  const int connections = genome.cppn().connections_size();
  MutateCppn(genome, Only(&CppnMutationSettings::delete_neuron_probability), 1.0, rng);
  EXPECT_EQ(HiddenCount(genome.cppn()), 0);
  EXPECT_EQ(genome.cppn().connections_size(), connections - 2);
  for (const auto& c : genome.cppn().connections()) {
    EXPECT_NE(c.source(), hidden);
    EXPECT_NE(c.target(), hidden);
  }
  // Without hidden neurons it does nothing.
  const v1::Genome before = genome;
  MutateCppn(genome, Only(&CppnMutationSettings::delete_neuron_probability), 1.0, rng);
  EXPECT_EQ(genome.SerializeAsString(), before.SerializeAsString());
}

CppnMutationSettings OnlyAddConnection(bool duplicates) {
  CppnMutationSettings s = Only(&CppnMutationSettings::add_connection_probability);
  s.add_connection_duplicates = duplicates;
  return s;
}

TEST(CppnMutation, AddConnectionIsFeedForwardAndWithoutDuplicatesNew) {
  random::Rng rng(3);
  int added = 0;
  for (int trial = 0; trial < 300; ++trial) {
    v1::Genome genome = genome::RandomGenome(v1::ENCODING_CPG, rng);
    for (int i = 0; i < 4; ++i) MutateCppn(genome, Only(&CppnMutationSettings::add_neuron_probability), 1.0, rng);
    const int before = genome.cppn().connections_size();
    MutateCppn(genome, OnlyAddConnection(false), 1.0, rng);
    ASSERT_LE(genome.cppn().connections_size(), before + 1);
    added += genome.cppn().connections_size() - before;
    genome::ValidateGenome(genome);  // acyclic, no edge into an input
    ASSERT_FALSE(HasDuplicateEdge(genome.cppn()));
  }
  EXPECT_GT(added, 100);
}

TEST(CppnMutation, AddConnectionWithoutDuplicatesIsANoOpOnTheInitialGenome) {
  // Initial genomes wire every input to every output: the only sources are inputs and every
  // allowed target is already connected, so nothing new can be added.
  random::Rng rng(4);
  v1::Genome genome = genome::RandomGenome(v1::ENCODING_SUPG, rng);
  const std::string before = genome.SerializeAsString();
  MutateCppn(genome, OnlyAddConnection(false), 1.0, rng);
  EXPECT_EQ(genome.SerializeAsString(), before);
}

TEST(CppnMutation, AddConnectionAsNn2AddsAParallelEdgeOnTheInitialGenome) {
  // nn2's DnnFF::_add_conn excludes only the source's ancestors and the inputs, so on an initial
  // genome it always adds a second edge from an input to an output, with a fresh weight.
  random::Rng rng(4);
  std::set<std::pair<std::uint32_t, std::uint32_t>> drawn;
  for (int trial = 0; trial < 200; ++trial) {
    v1::Genome genome = genome::RandomGenome(v1::ENCODING_SUPG, rng);
    const int before = genome.cppn().connections_size();
    MutateCppn(genome, OnlyAddConnection(true), 1.0, rng);
    ASSERT_EQ(genome.cppn().connections_size(), before + 1);
    ASSERT_TRUE(HasDuplicateEdge(genome.cppn()));
    const auto& added = genome.cppn().connections(before);
    drawn.emplace(added.source(), added.target());
    ASSERT_GE(added.weight(), genome::kCppnWeightMin);
    ASSERT_LE(added.weight(), genome::kCppnWeightMax);
    genome::ValidateGenome(genome);
  }
  EXPECT_EQ(drawn.size(), 4u * 2u);  // every (input, output) pair of the 4-input, 2-output SUPG CPPN
}

TEST(CppnMutation, DeleteConnectionRemovesOne) {
  random::Rng rng(5);
  v1::Genome genome = genome::RandomGenome(v1::ENCODING_CPG, rng);
  MutateCppn(genome, Only(&CppnMutationSettings::delete_connection_probability), 1.0, rng);
  EXPECT_EQ(genome.cppn().connections_size(), 9);
}

TEST(CppnMutation, ActivationRedrawUsesTheEncodingSetAndSparesInputs) {
  random::Rng rng(6);
  std::set<int> seen;
  for (int trial = 0; trial < 200; ++trial) {
    v1::Genome genome = genome::RandomGenome(v1::ENCODING_SUPG, rng);
    MutateCppn(genome, Only(&CppnMutationSettings::activation_probability), 1.0, rng);
    for (const auto& n : genome.cppn().neurons()) {
      if (n.role() == v1::NEURON_ROLE_INPUT) {
        EXPECT_EQ(n.activation(), v1::ACTIVATION_LINEAR);
      } else {
        seen.insert(n.activation());
      }
    }
    genome::ValidateGenome(genome);
  }
  EXPECT_EQ(seen.size(), genome::TraitsOf(v1::ENCODING_SUPG).activations.size());
}

class CppnWeightIntensity : public ::testing::TestWithParam<double> {};

TEST_P(CppnWeightIntensity, RateAndPerturbationScaleWithK) {
  const double k = GetParam();
  CppnMutationSettings settings = Only(&CppnMutationSettings::weight_probability);
  settings.weight_probability = 0.1;
  random::Rng rng(8);
  std::size_t connections = 0, changed = 0;
  double total_gene_change = 0.0;
  for (int trial = 0; trial < 4000; ++trial) {
    v1::Genome genome = genome::RandomGenome(v1::ENCODING_CPG, rng);
    for (auto& c : *genome.mutable_cppn()->mutable_connections()) c.set_weight(0.0);  // gene 0.5
    MutateCppn(genome, settings, k, rng);
    for (const auto& c : genome.cppn().connections()) {
      ++connections;
      ASSERT_GE(c.weight(), genome::kCppnWeightMin);
      ASSERT_LE(c.weight(), genome::kCppnWeightMax);
      if (c.weight() != 0.0) {
        ++changed;
        total_gene_change += std::fabs(c.weight()) / 4.0;
      }
    }
  }
  const double p = std::min(1.0, 0.1 * k);
  EXPECT_NEAR(static_cast<double>(changed) / connections, p, 5.0 * std::sqrt(p * (1 - p) / connections));
  // Gene change k |delta| clipped at 0.5; for k <= 1 the clip is negligible: k / (eta + 2).
  if (k <= 1.0) {
    EXPECT_NEAR(total_gene_change / changed, k / 12.0, 0.05 * k / 12.0);
  } else {
    EXPECT_GT(total_gene_change / changed, 2.5 / 12.0);
  }
}

INSTANTIATE_TEST_SUITE_P(SpecIntensities, CppnWeightIntensity, ::testing::Values(0.25, 1.0, 4.0));

TEST(CppnMutation, StructuralRatesScaleWithIntensity) {
  // Delete-connection fires with probability min(1, 0.1 k): count removals over many calls.
  CppnMutationSettings settings = Only(&CppnMutationSettings::delete_connection_probability);
  settings.delete_connection_probability = 0.1;
  random::Rng rng(10);
  for (double k : {0.25, 1.0, 4.0}) {
    int fired = 0;
    constexpr int kTrials = 40000;
    v1::Genome base = genome::RandomGenome(v1::ENCODING_CPG, rng);
    for (int t = 0; t < kTrials; ++t) {
      v1::Genome genome = base;
      MutateCppn(genome, settings, k, rng);
      fired += genome.cppn().connections_size() < base.cppn().connections_size();
    }
    const double p = std::min(1.0, 0.1 * k);
    EXPECT_NEAR(fired / static_cast<double>(kTrials), p, 5.0 * std::sqrt(p * (1 - p) / kTrials)) << k;
  }
}

TEST(CppnMutation, SameSeedSameResult) {
  auto run = [](std::uint64_t seed) {
    random::Rng rng(seed);
    v1::Genome genome = genome::RandomGenome(v1::ENCODING_ANN, rng);
    for (int i = 0; i < 200; ++i) MutateCppn(genome, {}, 1.0, rng);
    return genome.SerializeAsString();
  };
  EXPECT_EQ(run(77), run(77));
  EXPECT_NE(run(77), run(78));
}

}  // namespace
}  // namespace evosig::hexapod
