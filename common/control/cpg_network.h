// The 12 coupled phase oscillators of protocol §3.2:
//   dθ_i/dt = 2πF + Σ_j α_j w sin(θ_j − θ_i − φ_ij),  α_i'' = β(β/4 (A_i − α_i) − α_i'),  γ_i = α_i cos θ_i
// integrated by explicit Euler, every right-hand side from the previous state (as the original code).
#pragma once

#include <array>
#include <cmath>

#include "common/control/layout.h"

namespace evosig::control {

struct CpgParameters {
  std::array<double, kOscillators> amplitude{};    // A_i, radians
  std::array<double, kTreeCouplings> tree_bias{};  // φ on kTreeCouplingPairs, radians in [0, 2π]
  double frequency = 1.0;                          // F, Hz
  double coupling_weight = 20.0;                   // w
  double beta = 10.0;                              // β
};

class CpgNetwork {
 public:
  explicit CpgNetwork(const CpgParameters& parameters);

  // θ = tiny deterministic jitter, α = A, α' = 0.
  void Reset();
  void Advance(double dt);
  double Output(int i) const { return alpha_[i] * std::cos(theta_[i]); }
  void SetPhase(int i, double theta) { theta_[i] = theta; }

  double phase(int i) const { return theta_[i]; }
  double amplitude(int i) const { return alpha_[i]; }
  // φ_ij for every ordered pair (0 where i and j are not coupled).
  double bias(int i, int j) const { return bias_[i][j]; }
  bool coupled(int i, int j) const { return coupled_[i][j]; }

 private:
  CpgParameters parameters_;
  std::array<std::array<double, kOscillators>, kOscillators> bias_{};
  std::array<std::array<bool, kOscillators>, kOscillators> coupled_{};
  std::array<double, kOscillators> theta_{}, alpha_{}, alpha_rate_{};
};

}  // namespace evosig::control
