// Direct, CPG and CPG-f/b: the coupled oscillators of protocol §3.2 driving the joints, open loop or
// with the phase reset of CPG-f/b.
#pragma once

#include "common/control/controller.h"
#include "common/control/cpg_network.h"
#include "common/control/cppn.h"

namespace evosig::control {

// The oscillator amplitudes' upper bounds: s1 oscillators get s1_range, s2 oscillators s2_range.
std::array<double, kOscillators> OscillatorAmplitudeBounds(const v1::SimulationSettings& settings);

// Direct genome: gene i (i < 12) = A_i / bound_i, gene 12 + k = φ_k / 2π.
CpgParameters CpgParametersFromGenes(const v1::Genome& genome, const v1::SimulationSettings& settings);
// CPPN genome: A_i = (o0(x_i, y_i, 0, 0) + 1)/2 · bound_i, φ_ij = (o1(x_i, y_i, x_j, y_j) + 1) π,
// every input (the bias too) multiplied by 3 as in the original code.
CpgParameters CpgParametersFromCppn(const Cppn& cppn, const v1::SimulationSettings& settings);

// CPG-f/b's phase reset at a touchdown: the s1 oscillator's phase jumps to the anterior extreme
// position, either after the step's Euler integration (the authors' code: the touchdown step's
// target is exactly A·cos(AEP)) or before it.
enum class PhaseReset { kNone, kAfterIntegration, kBeforeIntegration };

class CpgController : public Controller {
 public:
  CpgController(const CpgParameters& parameters, PhaseReset phase_reset, double dt);
  void Reset() override;
  void Step(double t, const FootContacts& contacts, JointTargets& targets) override;
  const CpgNetwork& network() const { return network_; }

 private:
  CpgNetwork network_;
  PhaseReset phase_reset_;
  double dt_;
  TouchdownDetector touchdowns_;
};

}  // namespace evosig::control
