// Checks a genome before anything develops it, so bad input gets a message naming the problem
// instead of a crash or a silent nonsense controller.
#pragma once

#include <stdexcept>
#include <string>

#include "proto/genome.pb.h"

namespace evosig::genome {

class InvalidGenome : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Limits that keep a hostile or corrupted genome from exhausting a worker.
inline constexpr int kMaxCppnNeurons = 1000;
inline constexpr int kMaxCppnConnections = 20000;

// Throws InvalidGenome naming the first problem found: unknown encoding, wrong gene count, a
// non-finite or out-of-range value, duplicate or dangling neuron ids, wrong port counts, a
// forbidden activation function, a connection into an input, or a cycle.
void ValidateGenome(const v1::Genome& genome);

}  // namespace evosig::genome
