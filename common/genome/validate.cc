#include "common/genome/validate.h"

#include <cmath>
#include <unordered_map>
#include <vector>

#include "common/genome/encoding.h"

namespace evosig::genome {
namespace {

[[noreturn]] void Fail(const std::string& what) { throw InvalidGenome("invalid genome: " + what); }

void ValidateDirect(const v1::Genome& genome) {
  if (genome.direct_genes_size() != kDirectGeneCount)
    Fail("direct encoding needs " + std::to_string(kDirectGeneCount) + " genes, got " +
         std::to_string(genome.direct_genes_size()));
  for (int i = 0; i < genome.direct_genes_size(); ++i) {
    double g = genome.direct_genes(i);
    if (!std::isfinite(g) || g < 0.0 || g > 1.0)
      Fail("direct gene " + std::to_string(i) + " = " + std::to_string(g) + " is outside [0, 1]");
  }
  if (genome.cppn().neurons_size() > 0) Fail("direct encoding carries a CPPN");
}

bool Allowed(const EncodingTraits& traits, v1::Activation a) {
  for (auto allowed : traits.activations)
    if (allowed == a) return true;
  return false;
}

void ValidateCppn(const v1::Genome& genome, const EncodingTraits& traits) {
  const v1::Cppn& cppn = genome.cppn();
  if (genome.direct_genes_size() > 0) Fail(std::string(traits.name) + " encoding carries direct genes");
  if (cppn.neurons_size() > kMaxCppnNeurons)
    Fail("CPPN has " + std::to_string(cppn.neurons_size()) + " neurons, more than the limit " +
         std::to_string(kMaxCppnNeurons));
  if (cppn.connections_size() > kMaxCppnConnections)
    Fail("CPPN has " + std::to_string(cppn.connections_size()) + " connections, more than the limit " +
         std::to_string(kMaxCppnConnections));

  std::unordered_map<std::uint32_t, int> index;
  int inputs = 0, outputs = 0;
  for (int i = 0; i < cppn.neurons_size(); ++i) {
    const auto& n = cppn.neurons(i);
    if (!index.emplace(n.id(), i).second) Fail("neuron id " + std::to_string(n.id()) + " appears twice");
    if (n.id() >= cppn.next_neuron_id())
      Fail("neuron id " + std::to_string(n.id()) + " is not below next_neuron_id " +
           std::to_string(cppn.next_neuron_id()));
    switch (n.role()) {
      case v1::NEURON_ROLE_INPUT:
        ++inputs;
        break;
      case v1::NEURON_ROLE_OUTPUT:
        ++outputs;
        [[fallthrough]];
      case v1::NEURON_ROLE_HIDDEN:
        if (!Allowed(traits, n.activation()))
          Fail("neuron " + std::to_string(n.id()) + " has activation " + v1::Activation_Name(n.activation()) +
               ", not allowed for " + std::string(traits.name));
        break;
      default:
        Fail("neuron " + std::to_string(n.id()) + " has no valid role");
    }
  }
  if (inputs != traits.cppn_inputs)
    Fail(std::string(traits.name) + " CPPN needs " + std::to_string(traits.cppn_inputs) + " inputs, got " +
         std::to_string(inputs));
  if (outputs != traits.cppn_outputs)
    Fail(std::string(traits.name) + " CPPN needs " + std::to_string(traits.cppn_outputs) + " outputs, got " +
         std::to_string(outputs));

  const int n = cppn.neurons_size();
  std::vector<std::vector<int>> successors(n);
  std::vector<int> indegree(n, 0);
  for (int c = 0; c < cppn.connections_size(); ++c) {
    const auto& conn = cppn.connections(c);
    const std::string which = "connection " + std::to_string(c) + " (" + std::to_string(conn.source()) + " -> " +
                              std::to_string(conn.target()) + ")";
    auto s = index.find(conn.source());
    auto t = index.find(conn.target());
    if (s == index.end() || t == index.end()) Fail(which + " names a neuron that does not exist");
    if (cppn.neurons(t->second).role() == v1::NEURON_ROLE_INPUT) Fail(which + " enters an input neuron");
    if (!std::isfinite(conn.weight()) || conn.weight() < kCppnWeightMin || conn.weight() > kCppnWeightMax)
      Fail(which + " has weight " + std::to_string(conn.weight()) + " outside [-2, 2]");
    successors[s->second].push_back(t->second);
    ++indegree[t->second];
  }
  // Kahn's algorithm: anything left unvisited lies on a cycle.
  std::vector<int> ready;
  for (int i = 0; i < n; ++i)
    if (indegree[i] == 0) ready.push_back(i);
  int visited = 0;
  while (!ready.empty()) {
    int v = ready.back();
    ready.pop_back();
    ++visited;
    for (int w : successors[v])
      if (--indegree[w] == 0) ready.push_back(w);
  }
  if (visited != n) Fail("CPPN has a cycle");
}

}  // namespace

void ValidateGenome(const v1::Genome& genome) {
  const EncodingTraits* traits = nullptr;
  try {
    traits = &TraitsOf(genome.encoding());
  } catch (const std::invalid_argument&) {
    Fail("unknown encoding " + std::to_string(static_cast<int>(genome.encoding())));
  }
  if (traits->uses_cppn)
    ValidateCppn(genome, *traits);
  else
    ValidateDirect(genome);
}

}  // namespace evosig::genome
