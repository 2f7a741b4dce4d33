// The initial genomes of protocol §3.1 / §3.3, drawn from a project-owned random stream.
#pragma once

#include "common/random/rng.h"
#include "proto/genome.pb.h"

namespace evosig::genome {

// Direct: 23 genes uniform in [0, 1]. CPPN encodings: no hidden neurons, every input (the bias
// included) wired to every output with a weight uniform in [-2, 2], output activation functions
// uniform over the encoding's set. Neuron ids: inputs 0..n-1 (bias last), then the outputs.
v1::Genome RandomGenome(v1::Encoding encoding, random::Rng& rng);

// A uniformly drawn activation function allowed for the encoding.
v1::Activation RandomActivation(v1::Encoding encoding, random::Rng& rng);

}  // namespace evosig::genome
