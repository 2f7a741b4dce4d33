// Mutation of a CPPN genome (protocol §4; nn2's DnnFF::mutate, gen_dnn_ff.hpp, as read in
// docs/fidelity.md). One call tries, in this order:
//   1. each connection: with p_weight, polynomial mutation of its gene g = (w + 2)/4 on [0, 1]
//      (sferes2's simple form, eta_m), w = 4g - 2;
//   2. each hidden and output neuron: with p_activation, a uniform redraw over the encoding's
//      activation functions (it may redraw the same one); inputs have no activation to change;
//   3. add connection (once, with p_add_connection): a source drawn uniformly among the inputs and
//      hidden neurons, a target drawn uniformly among the hidden and output neurons that are not
//      the source and cannot reach the source (no cycle). As nn2's DnnFF::_add_conn does, a target
//      the source already feeds may be drawn: the new edge runs in parallel with the old one
//      (add_connection_duplicates; when false such targets are excluded, so on a CPPN without
//      hidden neurons the operator does nothing). Nothing happens when the set is empty or the
//      connection limit is reached; the weight is uniform in [-2, 2];
//   4. delete connection (once, p_delete_connection): a uniformly drawn connection;
//   5. add neuron (once, p_add_neuron): a uniformly drawn connection s -> t is replaced by
//      s -> n -> t, both halves with the old weight; n is a new hidden neuron with a uniformly
//      drawn activation and id next_neuron_id; skipped at the neuron or connection limit;
//   6. delete neuron (once, p_delete_neuron): a uniformly drawn hidden neuron and all its edges.
// With intensity k every probability is multiplied by k (capped at 1) and every polynomial delta
// by k (then clipped), or eta_m is divided by k (intensity_reading). The result always passes ValidateGenome when the
// input did.
#pragma once

#include "common/genome/validate.h"
#include "common/random/rng.h"
#include "master/moea/polynomial_mutation.h"
#include "proto/genome.pb.h"

namespace evosig::hexapod {

struct CppnMutationSettings {
  double weight_probability = 0.1;
  double weight_eta = 10.0;
  double activation_probability = 0.01;
  double add_connection_probability = 0.05;
  double delete_connection_probability = 0.1;
  double add_neuron_probability = 0.05;
  double delete_neuron_probability = 0.01;
  // Structural additions stop at these sizes, so a genome never exceeds what a worker accepts.
  int max_neurons = genome::kMaxCppnNeurons;
  int max_connections = genome::kMaxCppnConnections;
  bool add_connection_duplicates = true;
  moea::IntensityReading intensity_reading = moea::IntensityReading::kScalesStep;
};

// `genome` must be a valid CPPN genome (its encoding selects the activation functions).
void MutateCppn(v1::Genome& genome, const CppnMutationSettings& settings, double intensity, random::Rng& rng);

}  // namespace evosig::hexapod
