#include "common/control/cpg_controller.h"

#include <algorithm>
#include <numbers>

namespace evosig::control {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kCppnInputScale = 3.0;  // InputRescaleFactor of the original CPPN-CPG
}  // namespace

std::array<double, kOscillators> OscillatorAmplitudeBounds(const v1::SimulationSettings& settings) {
  std::array<double, kOscillators> bounds{};
  for (const auto& leg : kLegOscillators) {
    bounds[leg[0]] = settings.s1_range();
    bounds[leg[1]] = settings.s2_range();
  }
  return bounds;
}

static CpgParameters WithDynamics(const v1::SimulationSettings& settings) {
  CpgParameters p;
  p.frequency = settings.cpg_frequency();
  p.coupling_weight = settings.cpg_coupling_weight();
  p.beta = settings.cpg_beta();
  return p;
}

CpgParameters CpgParametersFromGenes(const v1::Genome& genome, const v1::SimulationSettings& settings) {
  CpgParameters p = WithDynamics(settings);
  const auto bounds = OscillatorAmplitudeBounds(settings);
  for (int i = 0; i < kOscillators; ++i) p.amplitude[i] = genome.direct_genes(i) * bounds[i];
  for (int k = 0; k < kTreeCouplings; ++k) p.tree_bias[k] = genome.direct_genes(kOscillators + k) * 2.0 * kPi;
  return p;
}

CpgParameters CpgParametersFromCppn(const Cppn& cppn, const v1::SimulationSettings& settings) {
  CpgParameters p = WithDynamics(settings);
  const auto bounds = OscillatorAmplitudeBounds(settings);
  const double s = kCppnInputScale;
  double out[2];
  for (int i = 0; i < kOscillators; ++i) {
    const Point2 a = OscillatorPosition(i);
    const double in[5] = {a.x * s, a.y * s, 0.0, 0.0, s};
    cppn.Query(in, out);
    p.amplitude[i] = (std::clamp(out[0], -1.0, 1.0) + 1.0) / 2.0 * bounds[i];
  }
  for (int k = 0; k < kTreeCouplings; ++k) {
    const Point2 a = OscillatorPosition(kTreeCouplingPairs[k][0]);
    const Point2 b = OscillatorPosition(kTreeCouplingPairs[k][1]);
    const double in[5] = {a.x * s, a.y * s, b.x * s, b.y * s, s};
    cppn.Query(in, out);
    p.tree_bias[k] = (std::clamp(out[1], -1.0, 1.0) + 1.0) * kPi;
  }
  return p;
}

CpgController::CpgController(const CpgParameters& parameters, PhaseReset phase_reset, double dt)
    : network_(parameters), phase_reset_(phase_reset), dt_(dt) {}

void CpgController::Reset() {
  network_.Reset();
  touchdowns_.Reset();
}

void CpgController::Step(double t, const FootContacts& contacts, JointTargets& targets) {
  // As the authors' controller, every call at t = 0 starts from the initial state, so a warm-up
  // call at t = 0 leaves no trace.
  if (t == 0.0) network_.Reset();
  const FootContacts touchdown = touchdowns_.Update(contacts);
  auto reset_touched_down = [&] {
    for (int leg = 0; leg < kLegs; ++leg)
      if (touchdown[leg])
        // The anterior extreme position with duty ratio 0.5: 2π(1 − 0.5) = π for the right legs,
        // 0 for the left legs (whose s1 axis is mirrored).
        network_.SetPhase(kLegOscillators[leg][0], leg < 3 ? kPi : 0.0);
  };
  if (phase_reset_ == PhaseReset::kBeforeIntegration) reset_touched_down();
  network_.Advance(dt_);
  if (phase_reset_ == PhaseReset::kAfterIntegration) reset_touched_down();
  for (int leg = 0; leg < kLegs; ++leg) {
    targets[leg][0] = network_.Output(kLegOscillators[leg][0]);
    targets[leg][1] = network_.Output(kLegOscillators[leg][1]);
  }
}

}  // namespace evosig::control
