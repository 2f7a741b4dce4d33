#include "common/genome/validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "common/genome/encoding.h"
#include "common/genome/random_genome.h"

namespace evosig::genome {
namespace {

void ExpectInvalid(const v1::Genome& g, const std::string& fragment) {
  try {
    ValidateGenome(g);
    FAIL() << "accepted a genome that should fail with: " << fragment;
  } catch (const InvalidGenome& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

v1::Genome Cppn(std::uint64_t seed = 3) {
  random::Rng rng(seed);
  return RandomGenome(v1::ENCODING_ANN, rng);
}

TEST(ValidateGenome, AcceptsEveryRandomInitialGenome) {
  random::Rng rng(1);
  for (auto e : AllEncodings())
    for (int i = 0; i < 50; ++i) EXPECT_NO_THROW(ValidateGenome(RandomGenome(e, rng)));
}

TEST(ValidateGenome, RejectsUnknownEncoding) {
  v1::Genome g;
  ExpectInvalid(g, "unknown encoding");
  g.set_encoding(static_cast<v1::Encoding>(42));
  ExpectInvalid(g, "unknown encoding 42");
}

TEST(ValidateGenome, RejectsWrongDirectGeneCountAndBadValues) {
  random::Rng rng(2);
  v1::Genome g = RandomGenome(v1::ENCODING_DIRECT, rng);
  g.add_direct_genes(0.5);
  ExpectInvalid(g, "needs 23 genes, got 24");
  g.mutable_direct_genes()->RemoveLast();
  g.set_direct_genes(4, std::nan(""));
  ExpectInvalid(g, "direct gene 4");
  g.set_direct_genes(4, 1.5);
  ExpectInvalid(g, "outside [0, 1]");
}

TEST(ValidateGenome, RejectsCycles) {
  v1::Genome g = Cppn();
  auto* cppn = g.mutable_cppn();
  auto* h = cppn->add_neurons();
  h->set_id(cppn->next_neuron_id());
  h->set_role(v1::NEURON_ROLE_HIDDEN);
  h->set_activation(v1::ACTIVATION_SINE);
  cppn->set_next_neuron_id(h->id() + 1);
  auto connect = [&](std::uint32_t s, std::uint32_t t) {
    auto* c = cppn->add_connections();
    c->set_source(s);
    c->set_target(t);
    c->set_weight(0.1);
  };
  connect(5, h->id());  // output 5 -> hidden -> output 5
  connect(h->id(), 5);
  ExpectInvalid(g, "cycle");
}

TEST(ValidateGenome, RejectsNaNAndOutOfRangeWeights) {
  v1::Genome g = Cppn();
  g.mutable_cppn()->mutable_connections(3)->set_weight(std::nan(""));
  ExpectInvalid(g, "connection 3");
  g.mutable_cppn()->mutable_connections(3)->set_weight(2.5);
  ExpectInvalid(g, "outside [-2, 2]");
}

TEST(ValidateGenome, RejectsStructuralNonsense) {
  struct Case {
    std::function<void(v1::Cppn&)> corrupt;
    std::string fragment;
  };
  const std::vector<Case> cases = {
      {[](v1::Cppn& c) { c.mutable_neurons(1)->set_id(0); }, "appears twice"},
      {[](v1::Cppn& c) { c.mutable_connections(0)->set_target(999); }, "does not exist"},
      {[](v1::Cppn& c) { c.mutable_connections(0)->set_target(1); }, "enters an input"},
      {[](v1::Cppn& c) { c.mutable_neurons(5)->set_role(v1::NEURON_ROLE_INPUT); }, "needs 5 inputs, got 6"},
      {[](v1::Cppn& c) { c.mutable_neurons(6)->set_role(v1::NEURON_ROLE_UNSPECIFIED); }, "no valid role"},
      {[](v1::Cppn& c) { c.mutable_neurons(6)->set_activation(v1::ACTIVATION_TANH_SINE); }, "not allowed for ann"},
      {[](v1::Cppn& c) { c.set_next_neuron_id(3); }, "not below next_neuron_id"},
      {[](v1::Cppn& c) {
         for (int i = 0; i < kMaxCppnNeurons + 1; ++i) c.add_neurons()->set_id(100 + i);
       },
       "more than the limit"},
  };
  for (const auto& k : cases) {
    v1::Genome g = Cppn();
    k.corrupt(*g.mutable_cppn());
    ExpectInvalid(g, k.fragment);
  }
}

TEST(ValidateGenome, RejectsMixedGenomes) {
  v1::Genome g = Cppn();
  g.add_direct_genes(0.5);
  ExpectInvalid(g, "carries direct genes");
}

}  // namespace
}  // namespace evosig::genome
