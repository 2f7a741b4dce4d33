#include "common/control/cpg_network.h"

#include <cmath>
#include <numbers>

namespace evosig::control {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

CpgNetwork::CpgNetwork(const CpgParameters& parameters) : parameters_(parameters) {
  auto set = [this](int i, int j, double phi) {
    bias_[i][j] = phi;
    bias_[j][i] = -phi;
    coupled_[i][j] = coupled_[j][i] = true;
  };
  for (int k = 0; k < kTreeCouplings; ++k)
    set(kTreeCouplingPairs[k][0], kTreeCouplingPairs[k][1], parameters.tree_bias[k]);
  auto phi = [this](int i, int j) { return bias_[i][j]; };
  // The six remaining couplings close every grid cell so that its biases sum to 2π
  // (original code: controllerPhase constructor), e.g. φ40 = 2π − (φ01 + φ15 + φ54).
  set(4, 0, kTwoPi - (phi(0, 1) + phi(1, 5) + phi(5, 4)));
  set(4, 8, kTwoPi - (phi(8, 9) + phi(9, 5) + phi(5, 4)));
  set(2, 1, kTwoPi - (phi(1, 5) + phi(5, 6) + phi(6, 2)));
  set(10, 9, kTwoPi - (phi(9, 5) + phi(5, 6) + phi(6, 10)));
  set(3, 7, kTwoPi - (phi(7, 6) + phi(6, 2) + phi(2, 3)));
  set(11, 7, kTwoPi - (phi(7, 6) + phi(6, 10) + phi(10, 11)));
  Reset();
}

void CpgNetwork::Reset() {
  for (int i = 0; i < kOscillators; ++i) {
    // The original drew θ ~ U[0, 1e-6); a fixed tiny spread keeps runs reproducible.
    theta_[i] = 1e-7 * (i + 1);
    alpha_[i] = parameters_.amplitude[i];
    alpha_rate_[i] = 0.0;
  }
}

void CpgNetwork::Advance(double dt) {
  const double w = parameters_.coupling_weight;
  const double beta = parameters_.beta;
  const double omega = kTwoPi * parameters_.frequency;
  std::array<double, kOscillators> theta_rate{};
  for (int i = 0; i < kOscillators; ++i) {
    double sum = 0.0;
    for (int j = 0; j < kOscillators; ++j)
      if (coupled_[i][j]) sum += alpha_[j] * w * std::sin(theta_[j] - theta_[i] - bias_[i][j]);
    theta_rate[i] = omega + sum;
  }
  for (int i = 0; i < kOscillators; ++i) {
    const double alpha_accel = beta * (beta / 4.0 * (parameters_.amplitude[i] - alpha_[i]) - alpha_rate_[i]);
    alpha_[i] += dt * alpha_rate_[i];
    alpha_rate_[i] += dt * alpha_accel;
    // Kept in [0, 2π) as the closed-loop original does; only differences and cos θ matter.
    theta_[i] = std::fmod(theta_[i] + dt * theta_rate[i], kTwoPi);
    if (theta_[i] < 0) theta_[i] += kTwoPi;
  }
}

}  // namespace evosig::control
