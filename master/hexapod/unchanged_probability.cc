#include "master/hexapod/unchanged_probability.h"

#include <algorithm>
#include <unordered_map>
#include <vector>

#include "common/genome/encoding.h"
#include "master/moea/real_variation.h"

namespace evosig::hexapod {
namespace {

// A gene drawn for mutation at a bound is pushed outwards (and clipped back) for half the uniform draws.
double GeneChangeProbability(double gene, double lower, double upper, double drawn) {
  return gene <= lower || gene >= upper ? drawn * 0.5 : drawn;
}

double DirectUnchanged(const v1::Genome& genome, const moea::RealVariationSettings& s, double k) {
  const double drawn = moea::ScaledProbability(s.mutation_probability, k);
  double p = 1.0;
  for (double gene : genome.direct_genes()) p *= 1.0 - GeneChangeProbability(gene, s.lower, s.upper, drawn);
  return p;
}

// The share of add-connection sources (inputs and hidden neurons, drawn uniformly) that have at least
// one target (cppn_mutation.cc's AddConnection: not the source, nothing that reaches it, no input, and
// without duplicates none it already feeds).
double AddConnectionTakesEffect(const v1::Cppn& cppn, const CppnMutationSettings& s) {
  if (cppn.connections_size() >= s.max_connections) return 0.0;
  const int n = cppn.neurons_size();
  std::unordered_map<std::uint32_t, int> index;
  for (int i = 0; i < n; ++i) index.emplace(cppn.neurons(i).id(), i);
  std::vector<std::vector<int>> predecessors(static_cast<std::size_t>(n)), successors(static_cast<std::size_t>(n));
  for (const auto& c : cppn.connections()) {
    predecessors[static_cast<std::size_t>(index.at(c.target()))].push_back(index.at(c.source()));
    successors[static_cast<std::size_t>(index.at(c.source()))].push_back(index.at(c.target()));
  }
  int sources = 0, effective = 0;
  for (int source = 0; source < n; ++source) {
    if (cppn.neurons(source).role() == v1::NEURON_ROLE_OUTPUT) continue;
    ++sources;
    std::vector<bool> excluded(static_cast<std::size_t>(n), false);
    std::vector<int> stack = {source};
    excluded[static_cast<std::size_t>(source)] = true;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int u : predecessors[static_cast<std::size_t>(v)])
        if (!excluded[static_cast<std::size_t>(u)]) excluded[static_cast<std::size_t>(u)] = true, stack.push_back(u);
    }
    if (!s.add_connection_duplicates)
      for (int t : successors[static_cast<std::size_t>(source)]) excluded[static_cast<std::size_t>(t)] = true;
    for (int t = 0; t < n; ++t)
      if (!excluded[static_cast<std::size_t>(t)] && cppn.neurons(t).role() != v1::NEURON_ROLE_INPUT) {
        ++effective;
        break;
      }
  }
  return sources == 0 ? 0.0 : static_cast<double>(effective) / sources;
}

double CppnUnchanged(const v1::Genome& genome, const CppnMutationSettings& s, double k) {
  const v1::Cppn& cppn = genome.cppn();
  const double weight_drawn = moea::ScaledProbability(s.weight_probability, k);
  double p = 1.0;
  for (const auto& c : cppn.connections())
    p *= 1.0 - GeneChangeProbability(
                   (c.weight() - genome::kCppnWeightMin) / (genome::kCppnWeightMax - genome::kCppnWeightMin), 0.0, 1.0,
                   weight_drawn);

  const auto& functions = genome::TraitsOf(genome.encoding()).activations;
  const double redraw = moea::ScaledProbability(s.activation_probability, k);
  int hidden = 0;
  for (const auto& neuron : cppn.neurons()) {
    if (neuron.role() == v1::NEURON_ROLE_INPUT) continue;
    if (neuron.role() == v1::NEURON_ROLE_HIDDEN) ++hidden;
    const double same = static_cast<double>(std::count(functions.begin(), functions.end(), neuron.activation())) /
                        static_cast<double>(functions.size());
    p *= 1.0 - redraw * (1.0 - same);
  }

  const int connections = cppn.connections_size();
  const double add = moea::ScaledProbability(s.add_connection_probability, k) * AddConnectionTakesEffect(cppn, s);
  const double remove = moea::ScaledProbability(s.delete_connection_probability, k);
  // Nothing added and nothing removed, or the added edge removed again (it is one of E + 1).
  p *= (1.0 - add) * (connections > 0 ? 1.0 - remove : 1.0) + add * remove / (connections + 1.0);
  const bool room = connections > 0 && cppn.neurons_size() < s.max_neurons && connections + 1 <= s.max_connections;
  if (room) p *= 1.0 - moea::ScaledProbability(s.add_neuron_probability, k);
  if (hidden > 0) p *= 1.0 - moea::ScaledProbability(s.delete_neuron_probability, k);
  return p;
}

}  // namespace

double UnchangedProbability(const v1::Genome& genome, const GenomeVariationSettings& settings, double intensity) {
  return genome::TraitsOf(genome.encoding()).uses_cppn ? CppnUnchanged(genome, settings.cppn, intensity)
                                                       : DirectUnchanged(genome, settings.direct, intensity);
}

}  // namespace evosig::hexapod
