#include "master/hexapod/cppn_mutation.h"

#include <algorithm>
#include <unordered_map>
#include <vector>

#include "common/genome/encoding.h"
#include "common/genome/random_genome.h"
#include "master/moea/polynomial_mutation.h"
#include "master/moea/real_variation.h"

namespace evosig::hexapod {
namespace {

constexpr double kWeightRange = genome::kCppnWeightMax - genome::kCppnWeightMin;

void MutateWeights(v1::Cppn& cppn, const CppnMutationSettings& s, double intensity, random::Rng& rng) {
  const double p = moea::ScaledProbability(s.weight_probability, intensity);
  for (auto& c : *cppn.mutable_connections()) {
    if (!rng.Bernoulli(p)) continue;
    const double gene = (c.weight() - genome::kCppnWeightMin) / kWeightRange;
    const double mutated = moea::PolynomialMutate(gene, 0.0, 1.0, s.weight_eta, moea::PolynomialForm::kSimple,
                                                  intensity, rng, s.intensity_reading);
    c.set_weight(
        std::clamp(mutated * kWeightRange + genome::kCppnWeightMin, genome::kCppnWeightMin, genome::kCppnWeightMax));
  }
}

void MutateActivations(v1::Genome& genome, const CppnMutationSettings& s, double intensity, random::Rng& rng) {
  const double p = moea::ScaledProbability(s.activation_probability, intensity);
  for (auto& n : *genome.mutable_cppn()->mutable_neurons()) {
    if (n.role() == v1::NEURON_ROLE_INPUT) continue;
    if (rng.Bernoulli(p)) n.set_activation(genome::RandomActivation(genome.encoding(), rng));
  }
}

// Neuron indices (positions in cppn.neurons) by id, and edges as index pairs.
struct Graph {
  std::unordered_map<std::uint32_t, int> index;
  std::vector<std::vector<int>> predecessors;
  std::vector<std::vector<int>> successors;
};

Graph BuildGraph(const v1::Cppn& cppn) {
  Graph g;
  const int n = cppn.neurons_size();
  g.index.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) g.index.emplace(cppn.neurons(i).id(), i);
  g.predecessors.resize(static_cast<std::size_t>(n));
  g.successors.resize(static_cast<std::size_t>(n));
  for (const auto& c : cppn.connections()) {
    const int s = g.index.at(c.source()), t = g.index.at(c.target());
    g.successors[static_cast<std::size_t>(s)].push_back(t);
    g.predecessors[static_cast<std::size_t>(t)].push_back(s);
  }
  return g;
}

void AddConnection(v1::Cppn& cppn, const CppnMutationSettings& s, random::Rng& rng) {
  if (cppn.connections_size() >= s.max_connections) return;
  std::vector<int> sources;
  for (int i = 0; i < cppn.neurons_size(); ++i)
    if (cppn.neurons(i).role() != v1::NEURON_ROLE_OUTPUT) sources.push_back(i);
  if (sources.empty()) return;
  const int source = sources[rng.Below(sources.size())];

  const Graph g = BuildGraph(cppn);
  // Excluded targets: the source and everything that reaches it (an edge to them closes a cycle);
  // without duplicates, also its current targets.
  std::vector<bool> excluded(static_cast<std::size_t>(cppn.neurons_size()), false);
  std::vector<int> stack = {source};
  excluded[static_cast<std::size_t>(source)] = true;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    for (int u : g.predecessors[static_cast<std::size_t>(v)])
      if (!excluded[static_cast<std::size_t>(u)]) {
        excluded[static_cast<std::size_t>(u)] = true;
        stack.push_back(u);
      }
  }
  if (!s.add_connection_duplicates)
    for (int t : g.successors[static_cast<std::size_t>(source)]) excluded[static_cast<std::size_t>(t)] = true;
  std::vector<int> targets;
  for (int i = 0; i < cppn.neurons_size(); ++i)
    if (!excluded[static_cast<std::size_t>(i)] && cppn.neurons(i).role() != v1::NEURON_ROLE_INPUT) targets.push_back(i);
  if (targets.empty()) return;
  const int target = targets[rng.Below(targets.size())];

  auto* c = cppn.add_connections();
  c->set_source(cppn.neurons(source).id());
  c->set_target(cppn.neurons(target).id());
  c->set_weight(rng.Uniform(genome::kCppnWeightMin, genome::kCppnWeightMax));
}

void DeleteConnection(v1::Cppn& cppn, random::Rng& rng) {
  if (cppn.connections_size() == 0) return;
  const int victim = static_cast<int>(rng.Below(static_cast<std::uint64_t>(cppn.connections_size())));
  cppn.mutable_connections()->erase(cppn.mutable_connections()->begin() + victim);
}

void AddNeuron(v1::Genome& genome, const CppnMutationSettings& s, random::Rng& rng) {
  v1::Cppn& cppn = *genome.mutable_cppn();
  if (cppn.connections_size() == 0 || cppn.neurons_size() >= s.max_neurons ||
      cppn.connections_size() + 1 > s.max_connections)
    return;
  const int split = static_cast<int>(rng.Below(static_cast<std::uint64_t>(cppn.connections_size())));
  const v1::Connection old = cppn.connections(split);
  cppn.mutable_connections()->erase(cppn.mutable_connections()->begin() + split);

  const std::uint32_t id = cppn.next_neuron_id();
  cppn.set_next_neuron_id(id + 1);
  auto* neuron = cppn.add_neurons();
  neuron->set_id(id);
  neuron->set_role(v1::NEURON_ROLE_HIDDEN);
  neuron->set_activation(genome::RandomActivation(genome.encoding(), rng));

  auto* in = cppn.add_connections();
  in->set_source(old.source());
  in->set_target(id);
  in->set_weight(old.weight());
  auto* out = cppn.add_connections();
  out->set_source(id);
  out->set_target(old.target());
  out->set_weight(old.weight());
}

void DeleteNeuron(v1::Cppn& cppn, random::Rng& rng) {
  std::vector<int> hidden;
  for (int i = 0; i < cppn.neurons_size(); ++i)
    if (cppn.neurons(i).role() == v1::NEURON_ROLE_HIDDEN) hidden.push_back(i);
  if (hidden.empty()) return;
  const int victim = hidden[rng.Below(hidden.size())];
  const std::uint32_t id = cppn.neurons(victim).id();
  cppn.mutable_neurons()->erase(cppn.mutable_neurons()->begin() + victim);
  auto* connections = cppn.mutable_connections();
  connections->erase(std::remove_if(connections->begin(), connections->end(),
                                    [id](const v1::Connection& c) { return c.source() == id || c.target() == id; }),
                     connections->end());
}

}  // namespace

void MutateCppn(v1::Genome& genome, const CppnMutationSettings& settings, double intensity, random::Rng& rng) {
  v1::Cppn& cppn = *genome.mutable_cppn();
  MutateWeights(cppn, settings, intensity, rng);
  MutateActivations(genome, settings, intensity, rng);
  if (rng.Bernoulli(moea::ScaledProbability(settings.add_connection_probability, intensity)))
    AddConnection(cppn, settings, rng);
  if (rng.Bernoulli(moea::ScaledProbability(settings.delete_connection_probability, intensity)))
    DeleteConnection(cppn, rng);
  if (rng.Bernoulli(moea::ScaledProbability(settings.add_neuron_probability, intensity)))
    AddNeuron(genome, settings, rng);
  if (rng.Bernoulli(moea::ScaledProbability(settings.delete_neuron_probability, intensity))) DeleteNeuron(cppn, rng);
}

}  // namespace evosig::hexapod
