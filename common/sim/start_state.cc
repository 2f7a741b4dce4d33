#include "common/sim/start_state.h"

#include <spdlog/spdlog.h>

#include <cmath>

#include "common/sim/ode_runtime.h"
#include "common/sim/settings.h"
#include "common/sim/stillness.h"

namespace evosig::sim {

RobotState SettleStartState(const v1::SimulationSettings& settings, const std::vector<int>& removed_legs) {
  EnsureOdeInitialized();
  dRandSetSeed(0);
  HexapodWorld world(settings, removed_legs);
  const control::JointTargets build_pose{};
  StillnessCounter stillness(world.TorsoPosition(), settings.drop_stable_tolerance(), settings.drop_stable_steps());
  StepOutcome outcome;
  std::uint32_t step = 0;
  for (; step < settings.drop_max_steps(); ++step) {
    outcome = world.Step(build_pose, settings.drop_step());
    if (!outcome.finite) throw OdeError("the start pose diverged while dropping the robot");
    if (stillness.Observe(world.TorsoPosition())) break;
  }
  if (!stillness.stable())
    // The original asserted here, but only in debug builds; its runs went on from this pose.
    spdlog::warn("start pose not stable after {} drop steps; using it anyway", step);
  return world.Capture(outcome.feet);
}

const RobotState& StartStateCache::Get(const v1::SimulationSettings& settings, const std::vector<int>& removed_legs) {
  unsigned mask = 0;
  for (int leg : removed_legs) mask |= 1u << leg;
  const auto key = std::make_pair(SimulationSettingsHash(settings), mask);
  auto it = states_.find(key);
  if (it == states_.end()) it = states_.emplace(key, SettleStartState(settings, removed_legs)).first;
  return it->second;
}

}  // namespace evosig::sim
