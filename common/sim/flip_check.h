// The flip check of the authors' Simu (protocol: protocol §1.4 step 5): after settling, every target
// is set to 0 and the world is stepped until the torso touches the ground, at most `max_steps`
// times; a robot that rests on its back (or falls onto it) then touches, and is dead.
#pragma once

#include <cstdint>

#include "common/sim/hexapod_world.h"

namespace evosig::sim {

struct FlipCheckOutcome {
  bool flipped = false;  // the torso touched the ground
  bool finite = true;    // false: the simulation diverged during the check
  std::uint32_t steps = 0;
};

// `torso_on_ground` is the torso flag of the last step before the check: the original tests it
// before its first step, so a torso already down is flipped without stepping.
FlipCheckOutcome RunFlipCheck(HexapodWorld& world, bool torso_on_ground, std::uint32_t max_steps, double dt);

}  // namespace evosig::sim
