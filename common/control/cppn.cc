#include "common/control/cppn.h"

#include <unordered_map>

#include "common/control/activation.h"

namespace evosig::control {

Cppn::Cppn(const v1::Cppn& genome) {
  const int n = genome.neurons_size();
  std::unordered_map<std::uint32_t, int> index;
  for (int i = 0; i < n; ++i) index.emplace(genome.neurons(i).id(), i);

  std::vector<std::vector<int>> incoming(n);  // connection indices entering each neuron
  std::vector<std::vector<int>> successors(n);
  std::vector<int> indegree(n, 0);
  for (int c = 0; c < genome.connections_size(); ++c) {
    int s = index.at(genome.connections(c).source());
    int t = index.at(genome.connections(c).target());
    incoming[t].push_back(c);
    successors[s].push_back(t);
    ++indegree[t];
  }

  // Slots: inputs first (port order), then the other neurons in a deterministic topological
  // order (Kahn's algorithm, lowest genome index first).
  std::vector<int> slot(n, -1);
  int next_slot = 0;
  for (int i = 0; i < n; ++i)
    if (genome.neurons(i).role() == v1::NEURON_ROLE_INPUT) {
      slot[i] = next_slot++;
      input_slots_.push_back(slot[i]);
    }
  const int first_computed = next_slot;
  std::vector<int> ready;
  for (int i = n - 1; i >= 0; --i)
    if (indegree[i] == 0) ready.push_back(i);
  std::vector<int> topo;
  while (!ready.empty()) {
    int v = ready.back();
    ready.pop_back();
    topo.push_back(v);
    for (int w : successors[v])
      if (--indegree[w] == 0) ready.push_back(w);
  }
  for (int v : topo)
    if (genome.neurons(v).role() != v1::NEURON_ROLE_INPUT) slot[v] = next_slot++;

  for (int v : topo) {
    const auto& neuron = genome.neurons(v);
    if (neuron.role() == v1::NEURON_ROLE_INPUT) continue;
    Node node{neuron.activation(), static_cast<int>(sources_.size()), static_cast<int>(incoming[v].size())};
    for (int c : incoming[v]) {
      sources_.push_back(slot[index.at(genome.connections(c).source())]);
      weights_.push_back(genome.connections(c).weight());
    }
    order_.push_back(node);
  }
  for (int i = 0; i < n; ++i)
    if (genome.neurons(i).role() == v1::NEURON_ROLE_OUTPUT) output_slots_.push_back(slot[i]);
  values_.assign(next_slot, 0.0);
  (void)first_computed;
}

void Cppn::Query(std::span<const double> inputs, std::span<double> outputs) const {
  for (std::size_t i = 0; i < input_slots_.size(); ++i) values_[input_slots_[i]] = inputs[i];
  const int base = static_cast<int>(input_slots_.size());
  for (std::size_t k = 0; k < order_.size(); ++k) {
    const Node& node = order_[k];
    double potential = 0.0;
    for (int e = node.first_edge; e < node.first_edge + node.edge_count; ++e)
      potential += weights_[e] * values_[sources_[e]];
    values_[base + static_cast<int>(k)] = Activate(node.activation, potential);
  }
  for (std::size_t o = 0; o < output_slots_.size(); ++o) outputs[o] = values_[output_slots_[o]];
}

}  // namespace evosig::control
