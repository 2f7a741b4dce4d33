// One evaluation (protocol §1.4-§1.5): genome -> controller -> 5 s of ODE -> settling -> result.
// This is the whole of a worker's science; it keeps no state between calls except the cache of
// settled start poses, which depends only on the settings and the removed legs.
#pragma once

#include <array>
#include <stdexcept>

#include "common/control/layout.h"
#include "common/sim/hexapod_world.h"
#include "common/sim/start_state.h"
#include "proto/evaluation.pb.h"

namespace evosig::eval {

// A task that cannot be evaluated (bad settings, bad leg numbers). Genome problems raise
// InvalidGenome (genome/validate.h).
class InvalidTask : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TraceSample {
  double time;
  std::array<double, 18> targets;  // per leg: s1, s2, s3 (radians)
  std::array<double, 18> angles;   // NaN for removed legs
  std::array<double, 3> torso_position;
  std::array<double, 4> torso_quaternion;                // (w, x, y, z)
  std::array<sim::BodyPose, sim::kTracedBodies> bodies;  // torso, then each leg's coxa, femur, tibia; NaN if removed
  control::FootContacts contacts;
};

class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void OnControlStep(const TraceSample& sample) = 0;
};

// Throws InvalidGenome or InvalidTask for bad input. The result carries the task's seed, so any
// stored result names the exact task that reproduces it. A simulation that blows up is not an error:
// it returns dead with DEATH_REASON_NON_FINITE and ODE's message in death_detail.
// `timers`, when given, accumulates the time spent inside ODE (for the benchmark).
v1::EvaluationResult Evaluate(const v1::EvaluationTask& task, sim::StartStateCache& start_states,
                              TraceSink* trace = nullptr, sim::PhysicsTimers* timers = nullptr);

// Checks the task's settings and removed legs; throws InvalidTask naming the problem.
void ValidateTask(const v1::EvaluationTask& task);

}  // namespace evosig::eval
