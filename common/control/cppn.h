// A CPPN compiled for fast queries: neurons in topological order, incoming edges in flat arrays.
// A query propagates once in that order, which equals nn2's synchronous update run for `depth`
// steps on a feed-forward graph (protocol §3.1).
#pragma once

#include <span>
#include <vector>

#include "proto/genome.pb.h"

namespace evosig::control {

class Cppn {
 public:
  // The genome must have passed ValidateGenome.
  explicit Cppn(const v1::Cppn& genome);

  int inputs() const { return static_cast<int>(input_slots_.size()); }
  int outputs() const { return static_cast<int>(output_slots_.size()); }

  // inputs.size() == inputs(), outputs.size() == outputs(); inputs in port order, bias last.
  void Query(std::span<const double> inputs, std::span<double> outputs) const;

 private:
  struct Node {
    v1::Activation activation;
    int first_edge;  // into sources_/weights_
    int edge_count;
  };
  std::vector<int> input_slots_;   // value slot of each input port
  std::vector<int> output_slots_;  // value slot of each output port
  std::vector<Node> order_;        // non-input neurons in topological order, slot = index + inputs
  std::vector<int> sources_;
  std::vector<double> weights_;
  mutable std::vector<double> values_;
};

}  // namespace evosig::control
