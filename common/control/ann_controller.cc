#include "common/control/ann_controller.h"

#include <cmath>
#include <numbers>

namespace evosig::control {

namespace {
constexpr int kSubSamples = 4;
constexpr double kInputScale = 3.0;
constexpr double kNeuronGain = 5.0;  // nn2's AfTanh: tanh(5·Σ + bias)

// Substrate positions: 12 servos (leg-major, s1 then s2), then the clock inputs.
Point2 InputPosition(int i) {
  if (i < kAnnOutputs) return kServoPositions[i / 2][i % 2];
  return i == kAnnOutputs ? Point2{0.0, 0.25} : Point2{0.0, -0.25};
}
}  // namespace

AnnWeights PaintAnnWeights(const Cppn& cppn) {
  AnnWeights w;
  double out[2];
  auto query = [&](Point2 a, Point2 b) {
    const double s = kInputScale;
    const double in[5] = {a.x * s, a.y * s, b.x * s, b.y * s, s};
    cppn.Query(in, out);
  };
  for (int h = 0; h < kAnnHidden; ++h)
    for (int i = 0; i < kAnnInputs; ++i) {
      query(InputPosition(i), InputPosition(h));
      w.input_to_hidden(h, i) = 2.0 * out[0];
    }
  for (int o = 0; o < kAnnOutputs; ++o)
    for (int h = 0; h < kAnnHidden; ++h) {
      query(InputPosition(h), InputPosition(o));
      w.hidden_to_output(o, h) = 2.0 * out[1];
    }
  for (int h = 0; h < kAnnHidden; ++h) {
    query(InputPosition(h), Point2{0.0, 0.0});
    w.hidden_bias(h) = 2.0 * out[0];
  }
  for (int o = 0; o < kAnnOutputs; ++o) {
    query(InputPosition(o), Point2{0.0, 0.0});
    w.output_bias(o) = 2.0 * out[1];
  }
  return w;
}

AnnController::AnnController(const Cppn& cppn, const v1::SimulationSettings& settings)
    : weights_(PaintAnnWeights(cppn)),
      dt_(settings.control_step()),
      s1_range_(settings.s1_range()),
      s2_range_(settings.s2_range()) {
  Reset();
}

void AnnController::Reset() { previous_.setZero(); }

Eigen::Matrix<double, kAnnOutputs, 1> AnnController::Propagate(const Eigen::Matrix<double, kAnnInputs, 1>& in) const {
  auto tanh = [](double v) { return std::tanh(v); };
  Eigen::Matrix<double, kAnnHidden, 1> hidden =
      (kNeuronGain * (weights_.input_to_hidden * in) + weights_.hidden_bias).unaryExpr(tanh);
  return (kNeuronGain * (weights_.hidden_to_output * hidden) + weights_.output_bias).unaryExpr(tanh);
}

void AnnController::Step(double t, const FootContacts& /*contacts*/, JointTargets& targets) {
  Eigen::Matrix<double, kAnnOutputs, 1> sum = Eigen::Matrix<double, kAnnOutputs, 1>::Zero();
  Eigen::Matrix<double, kAnnInputs, 1> in;
  for (int s = 0; s < kSubSamples; ++s) {
    const double ts = t + s * dt_ / kSubSamples;
    in.head<kAnnOutputs>() = previous_;
    in(kAnnOutputs) = std::sin(2.0 * std::numbers::pi * ts);
    in(kAnnOutputs + 1) = std::cos(2.0 * std::numbers::pi * ts);
    previous_ = Propagate(in);
    sum += previous_;
  }
  sum /= kSubSamples;
  for (int leg = 0; leg < kLegs; ++leg) {
    targets[leg][0] = sum(2 * leg) * s1_range_;
    targets[leg][1] = sum(2 * leg + 1) * s2_range_;
  }
}

}  // namespace evosig::control
