// ANN (protocol §3.3): minimal HyperNEAT. A CPPN paints the weights and biases of a 14-14-12 network
// on the servo substrate; the network is closed-loop on its own previous outputs plus a 1 Hz clock.
#pragma once

#include <Eigen/Core>

#include "common/control/controller.h"
#include "common/control/cppn.h"

namespace evosig::control {

inline constexpr int kAnnInputs = 14;
inline constexpr int kAnnHidden = 14;
inline constexpr int kAnnOutputs = 12;

struct AnnWeights {
  Eigen::Matrix<double, kAnnHidden, kAnnInputs> input_to_hidden;
  Eigen::Matrix<double, kAnnOutputs, kAnnHidden> hidden_to_output;
  Eigen::Matrix<double, kAnnHidden, 1> hidden_bias;
  Eigen::Matrix<double, kAnnOutputs, 1> output_bias;
};

// Weights 2·o0 (input→hidden) and 2·o1 (hidden→output) from the CPPN at (x1, y1, x2, y2) × 3;
// biases 2·o0(x, y, 0, 0) for hidden and 2·o1(x, y, 0, 0) for output neurons.
AnnWeights PaintAnnWeights(const Cppn& cppn);

class AnnController : public Controller {
 public:
  AnnController(const Cppn& cppn, const v1::SimulationSettings& settings);
  void Reset() override;
  void Step(double t, const FootContacts& contacts, JointTargets& targets) override;
  const AnnWeights& weights() const { return weights_; }
  // One network pass: inputs = previous outputs, sin, cos. Two synchronous nn2 updates of this
  // three-layer network equal one feed-forward pass, which is what this computes.
  Eigen::Matrix<double, kAnnOutputs, 1> Propagate(const Eigen::Matrix<double, kAnnInputs, 1>& in) const;

 private:
  AnnWeights weights_;
  double dt_, s1_range_, s2_range_;
  Eigen::Matrix<double, kAnnOutputs, 1> previous_;
};

}  // namespace evosig::control
