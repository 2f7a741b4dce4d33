#include "common/control/cppn.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/genome/random_genome.h"
#include "common/genome/validate.h"

namespace evosig::control {
namespace {

v1::Neuron* AddNeuron(v1::Cppn& c, std::uint32_t id, v1::NeuronRole role, v1::Activation a) {
  auto* n = c.add_neurons();
  n->set_id(id);
  n->set_role(role);
  n->set_activation(a);
  c.set_next_neuron_id(std::max(c.next_neuron_id(), id + 1));
  return n;
}
void Connect(v1::Cppn& c, std::uint32_t s, std::uint32_t t, double w) {
  auto* e = c.add_connections();
  e->set_source(s);
  e->set_target(t);
  e->set_weight(w);
}

// nn2's add-connection may add an edge parallel to an existing one (the default, docs/fidelity.md):
// the potential sums over edges, so a doubled edge acts as one edge of twice the weight.
TEST(Cppn, ParallelEdgesAddUp) {
  random::Rng rng(9);
  v1::Genome genome = genome::RandomGenome(v1::ENCODING_SUPG, rng);
  v1::Genome doubled = genome;
  *genome.mutable_cppn()->add_connections() = genome.cppn().connections(0);
  genome::ValidateGenome(genome);
  doubled.mutable_cppn()->mutable_connections(0)->set_weight(2 * genome.cppn().connections(0).weight());
  const Cppn a(genome.cppn()), b(doubled.cppn());
  const double in[4] = {0.4, -0.5, 0.3, 1.0};
  double out_a[2], out_b[2];
  a.Query(in, out_a);
  b.Query(in, out_b);
  EXPECT_DOUBLE_EQ(out_a[0], out_b[0]);
  EXPECT_DOUBLE_EQ(out_a[1], out_b[1]);
}

// inputs 0, 1 (bias); hidden 3 = gaussian(0.5 x − 1 bias); output 2 = sine(1.5 hidden + 0.25 x)
TEST(Cppn, QueryPropagatesInTopologicalOrder) {
  v1::Cppn c;
  AddNeuron(c, 0, v1::NEURON_ROLE_INPUT, v1::ACTIVATION_LINEAR);
  AddNeuron(c, 1, v1::NEURON_ROLE_INPUT, v1::ACTIVATION_LINEAR);
  AddNeuron(c, 2, v1::NEURON_ROLE_OUTPUT, v1::ACTIVATION_SINE);
  AddNeuron(c, 3, v1::NEURON_ROLE_HIDDEN, v1::ACTIVATION_GAUSSIAN);
  // Listed output-first so the order of the genome is not the order of evaluation.
  Connect(c, 3, 2, 1.5);
  Connect(c, 0, 2, 0.25);
  Connect(c, 0, 3, 0.5);
  Connect(c, 1, 3, -1.0);
  Cppn net(c);
  for (double x : {-1.0, 0.0, 0.7}) {
    const double in[2] = {x, 1.0};
    double out[1];
    net.Query(in, out);
    const double hidden = std::exp(-(0.5 * x - 1.0) * (0.5 * x - 1.0));
    EXPECT_DOUBLE_EQ(out[0], std::sin(1.5 * hidden + 0.25 * x));
  }
}

TEST(Cppn, InputsPassRawValuesAndUnconnectedOutputsSeeZero) {
  v1::Cppn c;
  AddNeuron(c, 0, v1::NEURON_ROLE_INPUT, v1::ACTIVATION_GAUSSIAN);  // its function is never applied
  AddNeuron(c, 1, v1::NEURON_ROLE_OUTPUT, v1::ACTIVATION_LINEAR);
  AddNeuron(c, 2, v1::NEURON_ROLE_OUTPUT, v1::ACTIVATION_GAUSSIAN);
  Connect(c, 0, 1, 1.0);
  Cppn net(c);
  const double in[1] = {2.4};
  double out[2];
  net.Query(in, out);
  EXPECT_DOUBLE_EQ(out[0], 2.4 / 3.0);
  EXPECT_DOUBLE_EQ(out[1], 1.0);  // gaussian(0)
}

TEST(Cppn, RandomInitialGenomeIsFullyConnectedAndValid) {
  random::Rng rng(11);
  for (auto encoding : {v1::ENCODING_CPG, v1::ENCODING_CPG_FB, v1::ENCODING_ANN, v1::ENCODING_SUPG}) {
    const v1::Genome g = genome::RandomGenome(encoding, rng);
    ASSERT_NO_THROW(genome::ValidateGenome(g));
    const int inputs = encoding == v1::ENCODING_SUPG ? 4 : 5;
    EXPECT_EQ(g.cppn().neurons_size(), inputs + 2);
    EXPECT_EQ(g.cppn().connections_size(), inputs * 2);
    for (const auto& e : g.cppn().connections()) {
      EXPECT_GE(e.weight(), -2.0);
      EXPECT_LE(e.weight(), 2.0);
    }
    Cppn net(g.cppn());
    EXPECT_EQ(net.inputs(), inputs);
    EXPECT_EQ(net.outputs(), 2);
  }
}

}  // namespace
}  // namespace evosig::control
