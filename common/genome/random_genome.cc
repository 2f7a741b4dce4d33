#include "common/genome/random_genome.h"

#include "common/genome/encoding.h"

namespace evosig::genome {

v1::Activation RandomActivation(v1::Encoding encoding, random::Rng& rng) {
  const auto& functions = TraitsOf(encoding).activations;
  return functions[rng.Below(functions.size())];
}

v1::Genome RandomGenome(v1::Encoding encoding, random::Rng& rng) {
  const EncodingTraits& traits = TraitsOf(encoding);
  v1::Genome genome;
  genome.set_encoding(encoding);
  if (!traits.uses_cppn) {
    for (int i = 0; i < kDirectGeneCount; ++i) genome.add_direct_genes(rng.Uniform01());
    return genome;
  }
  v1::Cppn* cppn = genome.mutable_cppn();
  std::uint32_t id = 0;
  for (int i = 0; i < traits.cppn_inputs; ++i) {
    auto* n = cppn->add_neurons();
    n->set_id(id++);
    n->set_role(v1::NEURON_ROLE_INPUT);
    n->set_activation(v1::ACTIVATION_LINEAR);
  }
  for (int o = 0; o < traits.cppn_outputs; ++o) {
    auto* n = cppn->add_neurons();
    n->set_id(id++);
    n->set_role(v1::NEURON_ROLE_OUTPUT);
    n->set_activation(RandomActivation(encoding, rng));
  }
  cppn->set_next_neuron_id(id);
  for (int i = 0; i < traits.cppn_inputs; ++i)
    for (int o = 0; o < traits.cppn_outputs; ++o) {
      auto* c = cppn->add_connections();
      c->set_source(static_cast<std::uint32_t>(i));
      c->set_target(static_cast<std::uint32_t>(traits.cppn_inputs + o));
      c->set_weight(rng.Uniform(kCppnWeightMin, kCppnWeightMax));
    }
  return genome;
}

}  // namespace evosig::genome
