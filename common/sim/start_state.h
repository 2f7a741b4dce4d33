// The settled start pose of protocol §1.4 step 1: the robot dropped with a fine step until it rests.
// It is computed once per robot variant (settings + removed legs) and every evaluation of that
// variant starts from an exact copy.
#pragma once

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "common/sim/hexapod_world.h"

namespace evosig::sim {

// Drops a freshly built robot with zero targets at `drop_step` until more than `drop_stable_steps`
// consecutive steps move the torso less than `drop_stable_tolerance` (at most `drop_max_steps`).
// Throws OdeError if the drop itself blows up.
RobotState SettleStartState(const v1::SimulationSettings& settings, const std::vector<int>& removed_legs);

class StartStateCache {
 public:
  const RobotState& Get(const v1::SimulationSettings& settings, const std::vector<int>& removed_legs);
  std::size_t size() const { return states_.size(); }

 private:
  std::map<std::pair<std::uint64_t, unsigned>, RobotState> states_;
};

}  // namespace evosig::sim
