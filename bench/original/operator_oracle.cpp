// The authors' variation operators, run without selection (bench/original/build_original_programs.sh
// compiles this against the extracted snapshots; nothing of theirs is in this repository).
//
// What runs is theirs: the SUPG experiment's Params (cut verbatim from hexa_supg_hyperneat.cpp),
// gen::Hnn (gen_hnn.hpp: random() and mutate() -> nn2 DnnFF::mutate) over an nn2 DnnFF whose weights
// are sferes2-2014 phen::Parameters<EvoFloat<1>> genes and whose activations are af_cppn.hpp's
// AfParams (a Sampled gene); for Direct, sferes2-2014's gen::EvoFloat<23> with the Params of their
// Direct experiment (GECCO16@2819c9b hexa_coupledcpg_direct.cpp: random(), cross() with SBX, mutate()
// with the polynomial mutation). Their random stream
// is ::rand() (sferes/misc/rand.hpp), seeded here with srand(--seed).
//
// evosig's counterpart is evosig-operator-walks (bench/evolution/operator_walks_main.cc); both write
// the same lines, bench/original/operator_compare.py compares them.
//
//   operator-oracle init-cppn N             N random initial CPPNs (Hnn::random)
//   operator-oracle write-starts N FILE     N random initial CPPNs as text genomes (the walks' starts)
//   operator-oracle walks FILE W STEPS...   W walks per start genome of FILE, state at each STEPS
//   operator-oracle init-direct N           N random Direct genomes (EvoFloat<23>::random)
//   operator-oracle direct FILE N           per parent pair of FILE, N offspring pairs
//   all with --seed S (first argument)
//
// Lines (the same from both programs):
//   cppn START WALK STEP NEURONS CONNECTIONS HIDDEN ACT_OUT0 ACT_OUT1 UNCHANGED HIDDEN_ACTS WEIGHTS
//     ACT_* are af_cppn.hpp's 0 sine, 1 sigmoid, 2 gaussian, 3 linear, 4 tanh; HIDDEN_ACTS and WEIGHTS
//     comma-separated ('-' when empty); UNCHANGED = 1 when the genome equals its start (no hidden
//     neuron, same edges with bit-identical weights, same output activations; the input neurons'
//     activation genes are not compared: Hnn::init forces them to linear).
//   direct PAIR MODE TRIAL CHILD g0,...,g22   MODE: init | sbx (CrossOver_f<sbx> alone, every trial) |
//     variation (EvoFloat::cross with its cross_rate, then mutate() on each child, as NSGA-II does)
#include <Eigen/Core>
#include <algorithm>
#include <boost/assign/list_of.hpp>
#include <boost/foreach.hpp>
#include <boost/multi_array.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <modules/nn2/phen_dnn.hpp>
#include <sferes/fit/fitness.hpp>
#include <sferes/gen/evo_float.hpp>
#include <sferes/misc.hpp>
#include <sferes/phen/parameters.hpp>
#include <sferes/stc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "gen_hnn.hpp"

using namespace sferes;
using namespace sferes::gen::dnn;
using namespace sferes::gen::evo_float;
#include "direct_params.hpp"  // struct Params of GECCO16@2819c9b hexa_coupledcpg_direct.cpp, as DirectParams
#include "params_only.hpp"    // struct Params of hexa_supg_hyperneat.cpp, verbatim

namespace {

typedef phen::Parameters<gen::EvoFloat<1, Params::cppn>, fit::FitDummy<>, Params::cppn> weight_t;
typedef gen::Hnn<weight_t, Params, Params::cppn> gen_t;
typedef gen_t::cppn_t cppn_t;
typedef cppn_t::vertex_desc_t vertex_t;
typedef cppn_t::graph_t graph_t;

// Their Direct genome is EvoFloat<NumOsc + 17 = 29, Params>, of which the controller reads 23 genes; the
// operators act on each gene independently (EvoFloat::mutate per gene, CrossOver_f<sbx> per gene once
// the pair is crossed), so 23 genes give the same per-gene distributions.
typedef gen::EvoFloat<23, DirectParams> direct_t;

[[noreturn]] void Fail(const std::string& what) {
  std::fprintf(stderr, "operator-oracle: %s\n", what.c_str());
  std::exit(2);
}

std::string Hex(float v) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", static_cast<double>(v));
  return b;
}

// ---- CPPN: state of a genome --------------------------------------------------------------------------
struct Edge {
  int source, target;  // 0..3 inputs, 4..5 outputs, -1 hidden
  float gene;
  bool operator<(const Edge& o) const {
    if (source != o.source) return source < o.source;
    if (target != o.target) return target < o.target;
    return gene < o.gene;
  }
  bool operator==(const Edge& o) const { return source == o.source && target == o.target && gene == o.gene; }
};

int Key(const cppn_t& c, vertex_t v) {
  for (size_t i = 0; i < c.get_inputs().size(); ++i)
    if (c.get_inputs()[i] == v) return static_cast<int>(i);
  for (size_t i = 0; i < c.get_outputs().size(); ++i)
    if (c.get_outputs()[i] == v) return static_cast<int>(c.get_inputs().size() + i);
  return -1;
}

struct Snapshot {
  std::vector<Edge> edges;
  int act0, act1, hidden;
};

Snapshot Snap(const cppn_t& c) {
  Snapshot s;
  const graph_t& g = c.get_graph();
  BGL_FORALL_EDGES_T(e, g, graph_t) {
    s.edges.push_back(Edge{Key(c, source(e, g)), Key(c, target(e, g)), g[e].get_weight().gen().data(0)});
  }
  std::sort(s.edges.begin(), s.edges.end());
  s.act0 = g[c.get_outputs()[0]].get_afparams().type();
  s.act1 = g[c.get_outputs()[1]].get_afparams().type();
  s.hidden = static_cast<int>(c.get_nb_neurons() - c.get_nb_inputs() - c.get_nb_outputs());
  return s;
}

void PrintCppn(int start, int walk, int step, const cppn_t& c, const Snapshot* origin) {
  const graph_t& g = c.get_graph();
  const Snapshot now = Snap(c);
  const bool unchanged = origin != nullptr && now.hidden == 0 && now.act0 == origin->act0 && now.act1 == origin->act1 &&
                         now.edges == origin->edges;
  std::string hidden_acts, weights;
  BGL_FORALL_VERTICES_T(v, g, graph_t) {
    if (c.is_input(v) || c.is_output(v)) continue;
    if (!hidden_acts.empty()) hidden_acts += ',';
    hidden_acts += std::to_string(g[v].get_afparams().type());
  }
  BGL_FORALL_EDGES_T(e, g, graph_t) {
    weight_t w = g[e].get_weight();
    w.develop();
    if (!weights.empty()) weights += ',';
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", static_cast<double>(w.data(0)));
    weights += b;
  }
  std::printf("cppn %d %d %d %zu %zu %d %d %d %d %s %s\n", start, walk, step, c.get_nb_neurons(),
              c.get_nb_connections(), now.hidden, now.act0, now.act1, unchanged ? 1 : 0,
              hidden_acts.empty() ? "-" : hidden_acts.c_str(), weights.empty() ? "-" : weights.c_str());
}

// ---- CPPN: text genomes (starts) -------------------------------------------------------------------
// Written: "genome NAME", "neuron ID input|output ACT|-", "connection SOURCE TARGET GENE_HEX WEIGHT_HEX",
// "end" (ids 0..3 inputs with the bias last, 4..5 outputs; no hidden neurons in a start).
void WriteStart(std::ostream& os, int index, const gen_t& gen) {
  const cppn_t& c = gen.cppn();
  const graph_t& g = c.get_graph();
  os << "genome start" << index << "\n";
  for (int i = 0; i < 4; ++i) os << "neuron " << i << " input -\n";
  for (int i = 0; i < 2; ++i)
    os << "neuron " << 4 + i << " output " << g[c.get_outputs()[i]].get_afparams().type() << "\n";
  BGL_FORALL_EDGES_T(e, g, graph_t) {
    weight_t w = g[e].get_weight();
    w.develop();
    os << "connection " << Key(c, source(e, g)) << " " << Key(c, target(e, g)) << " " << Hex(w.gen().data(0)) << " "
       << Hex(w.data(0)) << "\n";
  }
  os << "end\n";
}

std::vector<gen_t> ReadStarts(const std::string& path) {
  std::ifstream in(path.c_str());
  if (!in) Fail("cannot read " + path);
  std::vector<gen_t> out;
  std::string line;
  typedef nn::cppn::AfParams<Params::cppn> afp_t;
  cppn_t* c = nullptr;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string key;
    ss >> key;
    if (key == "genome") {
      out.push_back(gen_t());
      c = &out.back().cppn();
      c->set_nb_inputs(Params::cppn::dnn::nb_inputs);
      c->set_nb_outputs(Params::cppn::dnn::nb_outputs);
    } else if (key == "neuron") {
      int id;
      std::string role, act;
      ss >> id >> role >> act;
      if (role == "output") {
        afp_t a;
        a.set(std::atoi(act.c_str()), 0.0f);
        c->get_graph()[c->get_output(id - 4)].set_afparams(a);
      } else if (role != "input") {
        Fail(path + ": a start has inputs and outputs only");
      }
    } else if (key == "connection") {
      int s, t;
      std::string gene, weight;
      ss >> s >> t >> gene >> weight;
      weight_t w;
      w.gen().data(0, static_cast<float>(std::strtod(gene.c_str(), nullptr)));
      c->add_connection(s < 4 ? c->get_input(s) : c->get_output(s - 4), c->get_output(t - 4), w);
    } else if (key == "end" || key.empty()) {
    } else {
      Fail(path + ": unexpected " + key);
    }
  }
  return out;
}

// ---- Direct --------------------------------------------------------------------------------------
void PrintDirect(int pair, const char* mode, int trial, int child, const direct_t& d) {
  std::string genes;
  for (size_t i = 0; i < d.size(); ++i) {
    if (i) genes += ',';
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", static_cast<double>(d.data(i)));
    genes += b;
  }
  std::printf("direct %d %s %d %d %s\n", pair, mode, trial, child, genes.c_str());
}

// "pair NAME" then 46 floats (p1's 23 genes, then p2's), whitespace separated.
std::vector<std::pair<direct_t, direct_t> > ReadPairs(const std::string& path) {
  std::ifstream in(path.c_str());
  if (!in) Fail("cannot read " + path);
  std::vector<std::pair<direct_t, direct_t> > out;
  std::string key, name;
  while (in >> key >> name) {
    if (key != "pair") Fail(path + ": expected 'pair NAME'");
    direct_t a, b;
    for (int k = 0; k < 46; ++k) {
      std::string v;
      if (!(in >> v)) Fail(path + ": short pair " + name);
      const float f = static_cast<float>(std::strtod(v.c_str(), nullptr));
      if (k < 23)
        a.data(k, f);
      else
        b.data(k - 23, f);
    }
    out.push_back(std::make_pair(a, b));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() < 3 || args[0] != "--seed") Fail("usage: operator-oracle --seed S COMMAND ...");
  srand(static_cast<unsigned>(std::strtoul(args[1].c_str(), nullptr, 10)));
  const std::string cmd = args[2];
  if (cmd == "init-cppn" && args.size() == 4) {
    const int n = std::atoi(args[3].c_str());
    for (int i = 0; i < n; ++i) {
      gen_t g;
      g.random();
      PrintCppn(i, 0, 0, g.cppn(), nullptr);
    }
  } else if (cmd == "write-starts" && args.size() == 5) {
    std::ofstream os(args[4].c_str());
    for (int i = 0; i < std::atoi(args[3].c_str()); ++i) {
      gen_t g;
      g.random();
      WriteStart(os, i, g);
    }
  } else if (cmd == "walks" && args.size() >= 6) {
    const std::vector<gen_t> starts = ReadStarts(args[3]);
    const int walks = std::atoi(args[4].c_str());
    std::vector<int> at;
    for (size_t i = 5; i < args.size(); ++i) at.push_back(std::atoi(args[i].c_str()));
    const int last = *std::max_element(at.begin(), at.end());
    for (size_t s = 0; s < starts.size(); ++s) {
      const Snapshot origin = Snap(starts[s].cppn());
      for (int w = 0; w < walks; ++w) {
        gen_t g = starts[s];  // Hnn's operator= copies the CPPN (as NSGA-II's copies do)
        for (int step = 1; step <= last; ++step) {
          g.mutate();
          if (std::find(at.begin(), at.end(), step) != at.end())
            PrintCppn(static_cast<int>(s), w, step, g.cppn(), &origin);
        }
      }
    }
  } else if (cmd == "init-direct" && args.size() == 4) {
    for (int i = 0; i < std::atoi(args[3].c_str()); ++i) {
      direct_t d;
      d.random();
      PrintDirect(-1, "init", i, 0, d);
    }
  } else if (cmd == "direct" && args.size() == 5) {
    std::vector<std::pair<direct_t, direct_t> > pairs = ReadPairs(args[3]);
    const int n = std::atoi(args[4].c_str());
    sferes::gen::evo_float::CrossOver_f<direct_t, sferes::gen::evo_float::sbx> sbx_op;
    for (size_t p = 0; p < pairs.size(); ++p) {
      for (int t = 0; t < n; ++t) {
        direct_t c1, c2;  // fresh genomes, as phen::Indiv::cross creates them (Float's genes start at 0)
        sbx_op(pairs[p].first, pairs[p].second, c1, c2);
        PrintDirect(static_cast<int>(p), "sbx", t, 0, c1);
        PrintDirect(static_cast<int>(p), "sbx", t, 1, c2);
      }
      for (int t = 0; t < n; ++t) {
        direct_t c1, c2;
        pairs[p].first.cross(pairs[p].second, c1, c2);
        c1.mutate();
        c2.mutate();
        PrintDirect(static_cast<int>(p), "variation", t, 0, c1);
        PrintDirect(static_cast<int>(p), "variation", t, 1, c2);
      }
    }
  } else {
    Fail("unknown command or wrong arguments: " + cmd);
  }
  return 0;
}
