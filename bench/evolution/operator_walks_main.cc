// evosig's variation operators without selection, in the line format of bench/original's
// operator-oracle (the authors' nn2/sferes2 operators), so bench/original/operator_compare.py and the
// CTest original_operators can compare the two distributions.
//
//   evosig-operator-walks --seed S [--config-text TEXT] init-cppn N
//   evosig-operator-walks --seed S [--config-text TEXT] walks STARTS W STEP...
//   evosig-operator-walks --seed S [--config-text TEXT] init-direct N
//   evosig-operator-walks --seed S [--config-text TEXT] direct PAIRS N
//
// The operators and their settings are a run's: VariationSettings(ConfigFromText(TEXT)), TEXT
// defaulting to `preset: "paper"` (so `cppn_variation { add_connection_duplicates: false }` measures an
// option). The CPPN encoding is SUPG (the oracle runs the SUPG experiment's Params). Output lines:
//   cppn START WALK STEP NEURONS CONNECTIONS HIDDEN ACT_OUT0 ACT_OUT1 UNCHANGED HIDDEN_ACTS WEIGHTS
//   direct PAIR MODE TRIAL CHILD g0,...,g22
// with activations coded as af_cppn.hpp's 0..4 (evosig's ACTIVATION_* minus 1); see operator_oracle.cpp.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "common/genome/random_genome.h"
#include "common/random/rng.h"
#include "master/config/config.h"
#include "master/hexapod/genome_variation.h"

namespace {

using evosig::hexapod::GenomeVariationSettings;
using evosig::random::Rng;
namespace v1 = evosig::v1;

[[noreturn]] void Fail(const std::string& what) {
  std::fprintf(stderr, "evosig-operator-walks: %s\n", what.c_str());
  std::exit(2);
}

using Edge = std::tuple<std::uint32_t, std::uint32_t, double>;

struct Snapshot {
  std::vector<Edge> edges;
  int act0 = 0, act1 = 0, hidden = 0;
};

int Code(v1::Activation a) { return static_cast<int>(a) - 1; }  // ACTIVATION_SINE (1) -> 0 sine

Snapshot Snap(const v1::Genome& g) {
  Snapshot s;
  for (const auto& c : g.cppn().connections()) s.edges.emplace_back(c.source(), c.target(), c.weight());
  std::sort(s.edges.begin(), s.edges.end());
  int output = 0;
  for (const auto& n : g.cppn().neurons()) {
    if (n.role() == v1::NEURON_ROLE_HIDDEN) ++s.hidden;
    if (n.role() == v1::NEURON_ROLE_OUTPUT) (output++ == 0 ? s.act0 : s.act1) = Code(n.activation());
  }
  return s;
}

void PrintCppn(int start, int walk, int step, const v1::Genome& g, const Snapshot* origin) {
  const Snapshot now = Snap(g);
  const bool unchanged = origin != nullptr && now.hidden == 0 && now.act0 == origin->act0 && now.act1 == origin->act1 &&
                         now.edges == origin->edges;
  std::string hidden_acts, weights;
  for (const auto& n : g.cppn().neurons()) {
    if (n.role() != v1::NEURON_ROLE_HIDDEN) continue;
    if (!hidden_acts.empty()) hidden_acts += ',';
    hidden_acts += std::to_string(Code(n.activation()));
  }
  for (const auto& c : g.cppn().connections()) {
    if (!weights.empty()) weights += ',';
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", c.weight());
    weights += b;
  }
  std::printf("cppn %d %d %d %d %d %d %d %d %d %s %s\n", start, walk, step, g.cppn().neurons_size(),
              g.cppn().connections_size(), now.hidden, now.act0, now.act1, unchanged ? 1 : 0,
              hidden_acts.empty() ? "-" : hidden_acts.c_str(), weights.empty() ? "-" : weights.c_str());
}

// The oracle's start genomes ("genome", "neuron ID input|output ACT", "connection S T GENE WEIGHT", "end").
std::vector<v1::Genome> ReadStarts(const std::string& path) {
  std::ifstream in(path);
  if (!in) Fail("cannot read " + path);
  std::vector<v1::Genome> out;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    if (key == "genome") {
      out.emplace_back();
      out.back().set_encoding(v1::ENCODING_SUPG);
      out.back().mutable_cppn()->set_next_neuron_id(6);
    } else if (key == "neuron") {
      if (out.empty()) Fail(path + ": neuron before genome");
      std::uint32_t id = 0;
      std::string role, act;
      ss >> id >> role >> act;
      auto* n = out.back().mutable_cppn()->add_neurons();
      n->set_id(id);
      if (role == "input") {
        n->set_role(v1::NEURON_ROLE_INPUT);
      } else if (role == "output") {
        n->set_role(v1::NEURON_ROLE_OUTPUT);
        n->set_activation(static_cast<v1::Activation>(std::atoi(act.c_str()) + 1));
      } else {
        Fail(path + ": a start has inputs and outputs only");
      }
    } else if (key == "connection") {
      if (out.empty()) Fail(path + ": connection before genome");
      std::uint32_t s = 0, t = 0;
      std::string gene, weight;
      ss >> s >> t >> gene >> weight;
      auto* c = out.back().mutable_cppn()->add_connections();
      c->set_source(s);
      c->set_target(t);
      c->set_weight(std::strtod(weight.c_str(), nullptr));
    } else if (!key.empty() && key != "end") {
      Fail(path + ": unexpected " + key);
    }
  }
  return out;
}

void PrintDirect(int pair, const char* mode, int trial, int child, const v1::Genome& g) {
  std::string genes;
  for (int i = 0; i < g.direct_genes_size(); ++i) {
    if (i) genes += ',';
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", g.direct_genes(i));
    genes += b;
  }
  std::printf("direct %d %s %d %d %s\n", pair, mode, trial, child, genes.c_str());
}

std::vector<std::pair<v1::Genome, v1::Genome>> ReadPairs(const std::string& path) {
  std::ifstream in(path);
  if (!in) Fail("cannot read " + path);
  std::vector<std::pair<v1::Genome, v1::Genome>> out;
  std::string key, name;
  while (in >> key >> name) {
    if (key != "pair") Fail(path + ": expected 'pair NAME'");
    v1::Genome a, b;
    a.set_encoding(v1::ENCODING_DIRECT);
    b.set_encoding(v1::ENCODING_DIRECT);
    for (int k = 0; k < 46; ++k) {
      std::string v;
      if (!(in >> v)) Fail(path + ": short pair " + name);
      (k < 23 ? a : b).add_direct_genes(std::strtod(v.c_str(), nullptr));
    }
    out.emplace_back(std::move(a), std::move(b));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() < 3 || args[0] != "--seed")
    Fail("usage: evosig-operator-walks --seed S [--config-text TEXT] COMMAND ...");
  Rng rng(std::strtoull(args[1].c_str(), nullptr, 10));
  args.erase(args.begin(), args.begin() + 2);
  std::string config_text = "preset: \"paper\"";
  if (args.size() >= 2 && args[0] == "--config-text") {
    config_text = args[1];
    args.erase(args.begin(), args.begin() + 2);
  }
  if (args.empty()) Fail("no command");
  GenomeVariationSettings settings;
  try {
    settings = evosig::config::VariationSettings(evosig::config::ConfigFromText(config_text, "--config-text"));
  } catch (const std::exception& e) {
    Fail(std::string("bad --config-text: ") + e.what());
  }
  const std::string cmd = args[0];
  if (cmd == "init-cppn" && args.size() == 2) {
    for (int i = 0; i < std::atoi(args[1].c_str()); ++i)
      PrintCppn(i, 0, 0, evosig::genome::RandomGenome(v1::ENCODING_SUPG, rng), nullptr);
  } else if (cmd == "walks" && args.size() >= 4) {
    const std::vector<v1::Genome> starts = ReadStarts(args[1]);
    const int walks = std::atoi(args[2].c_str());
    std::vector<int> at;
    for (std::size_t i = 3; i < args.size(); ++i) at.push_back(std::atoi(args[i].c_str()));
    const int last = *std::max_element(at.begin(), at.end());
    for (std::size_t s = 0; s < starts.size(); ++s) {
      const Snapshot origin = Snap(starts[s]);
      for (int w = 0; w < walks; ++w) {
        v1::Genome g = starts[s];
        for (int step = 1; step <= last; ++step) {
          evosig::hexapod::MutateGenome(g, settings, 1.0, rng);
          if (std::find(at.begin(), at.end(), step) != at.end()) PrintCppn(static_cast<int>(s), w, step, g, &origin);
        }
      }
    }
  } else if (cmd == "init-direct" && args.size() == 2) {
    for (int i = 0; i < std::atoi(args[1].c_str()); ++i)
      PrintDirect(-1, "init", i, 0, evosig::genome::RandomGenome(v1::ENCODING_DIRECT, rng));
  } else if (cmd == "direct" && args.size() == 3) {
    const auto pairs = ReadPairs(args[1]);
    const int n = std::atoi(args[2].c_str());
    GenomeVariationSettings always = settings;  // "sbx": the crossover alone, applied to every pair
    always.direct.crossover_probability = 1.0;
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      for (int t = 0; t < n; ++t) {
        const auto children = evosig::hexapod::CrossGenomes(pairs[p].first, pairs[p].second, always, rng);
        PrintDirect(static_cast<int>(p), "sbx", t, 0, children.first);
        PrintDirect(static_cast<int>(p), "sbx", t, 1, children.second);
      }
      for (int t = 0; t < n; ++t) {
        auto children = evosig::hexapod::CrossGenomes(pairs[p].first, pairs[p].second, settings, rng);
        evosig::hexapod::MutateGenome(children.first, settings, 1.0, rng);
        evosig::hexapod::MutateGenome(children.second, settings, 1.0, rng);
        PrintDirect(static_cast<int>(p), "variation", t, 0, children.first);
        PrintDirect(static_cast<int>(p), "variation", t, 1, children.second);
      }
    }
  } else {
    Fail("unknown command or wrong arguments: " + cmd);
  }
  return 0;
}
