#include "common/sim/flip_check.h"

namespace evosig::sim {

FlipCheckOutcome RunFlipCheck(HexapodWorld& world, bool torso_on_ground, std::uint32_t max_steps, double dt) {
  FlipCheckOutcome outcome;
  const control::JointTargets neutral{};
  for (std::uint32_t i = 0; i < max_steps && !torso_on_ground; ++i) {
    const StepOutcome step = world.Step(neutral, dt);
    ++outcome.steps;
    if (!(outcome.finite = step.finite)) return outcome;
    torso_on_ground = step.torso_touched_ground;
  }
  outcome.flipped = torso_on_ground;
  return outcome;
}

}  // namespace evosig::sim
