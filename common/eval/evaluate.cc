#include "common/eval/evaluate.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "common/control/controller.h"
#include "common/genome/validate.h"
#include "common/sim/flip_check.h"
#include "common/sim/ode_runtime.h"
#include "common/sim/settings.h"
#include "common/sim/stillness.h"
#include "common/util/contact_bits.h"

namespace evosig {

namespace {

std::vector<int> RemovedLegs(const v1::EvaluationTask& task) {
  return {task.removed_legs().begin(), task.removed_legs().end()};
}

void Kill(v1::EvaluationResult& result, v1::DeathReason reason, const std::string& detail) {
  if (result.dead()) return;  // the first cause is the one reported
  result.set_dead(true);
  result.set_death_reason(reason);
  result.set_death_detail(detail);
}

TraceSample Sample(double t, const JointTargets& targets, const HexapodWorld& world, const FootContacts& contacts) {
  TraceSample s;
  s.time = t;
  for (int leg = 0; leg < kLegs; ++leg) {
    const double joint_targets[3] = {targets[leg][0], targets[leg][1], -targets[leg][1]};
    for (int j = 0; j < kJointsPerLeg; ++j) {
      s.targets[3 * leg + j] = joint_targets[j];
      s.angles[3 * leg + j] = world.has_leg(leg) ? world.JointAngle(leg, j) : std::numeric_limits<double>::quiet_NaN();
    }
  }
  s.torso_position = world.TorsoPosition();
  s.torso_quaternion = world.TorsoQuaternion();
  s.bodies = world.BodyPoses();
  s.contacts = contacts;
  return s;
}

void KillOnContactFlags(v1::EvaluationResult& result, const StepOutcome& flags, double t) {
  if (flags.torso_touched_ground)
    Kill(result, v1::DEATH_REASON_TORSO_CONTACT, "torso touched the ground at t = " + std::to_string(t));
  if (flags.legs_touched) Kill(result, v1::DEATH_REASON_LEG_COLLISION, "two legs touched at t = " + std::to_string(t));
}

bool DriftedTooFar(const std::array<double, 3>& from, const std::array<double, 3>& to, double limit) {
  for (int axis = 0; axis < 3; ++axis)
    if (std::abs(to[axis] - from[axis]) > limit) return true;
  return false;
}

// The run, the settling and the flip check, on a world restored to the start state (protocol §1.4 as
// the authors' Simu::_make_robot_init does it; each difference is a setting, docs/fidelity.md).
// Fills position, death and contacts of `result`; may throw OdeError.
void Simulate(const v1::EvaluationTask& task, const RobotState& start, v1::EvaluationResult& result, TraceSink* trace,
              PhysicsTimers* timers) {
  const auto& s = task.settings();
  HexapodWorld world(s, RemovedLegs(task));
  world.set_timers(timers);
  world.Restore(start, s.start_at_rest());
  auto controller = Develop(task.genome(), s);
  controller->Reset();

  const int rows = ControlSteps(s);
  const double dt = s.control_step();
  // BEFORE_STEP: row k, the death tests and the controller at step k all read the flags of physics
  // step k - 1; at k = 0 those of a fresh world, where nothing touches yet (the authors' robot is
  // cloned into a new environment for every evaluation).
  const bool rows_before_step = s.contact_rows() == v1::CONTACT_ROWS_BEFORE_STEP;
  std::string packed(PackedBytes(static_cast<std::size_t>(rows) * kLegs), '\0');
  auto record_row = [&packed](int k, const FootContacts& feet) {
    for (int leg = 0; leg < kLegs; ++leg)
      if (feet[leg]) SetBit(packed, static_cast<std::size_t>(k) * kLegs + leg);
  };
  FootContacts contacts = rows_before_step ? FootContacts{} : start.contacts;
  StepOutcome previous;  // flags of the last physics step; none before the first
  JointTargets targets{};
  std::uint32_t steps = 0, recorded = 0;
  bool finite = true, stopped = false;
  auto call_controller = [&](double t) {
    controller->Step(t, contacts, targets);
    if (task.record_joint_targets())
      for (const auto& leg : targets) {
        result.add_joint_targets(leg[0]);
        result.add_joint_targets(leg[1]);
        result.add_joint_targets(-leg[1]);
      }
  };
  if (s.controller_warmup_call()) call_controller(0.0);
  for (int k = 0; k < rows; ++k) {
    const double t = k * dt;
    call_controller(t);
    if (rows_before_step) {
      KillOnContactFlags(result, previous, t - dt);
      if (result.dead() && s.stop_at_death()) {
        stopped = true;
        break;
      }
      record_row(k, contacts);
      ++recorded;
    }
    const StepOutcome out = world.Step(targets, dt);
    ++steps;
    if (!(finite = out.finite)) break;
    contacts = out.feet;
    previous = out;
    if (!rows_before_step) {
      record_row(k, contacts);
      ++recorded;
      KillOnContactFlags(result, out, t);
    }
    if (trace) trace->OnControlStep(Sample(t, targets, world, contacts));
    if (!rows_before_step && result.dead() && s.stop_at_death()) {
      stopped = true;
      break;
    }
  }

  if (finite && !stopped) {
    // Post-run settling with the last targets held (protocol §1.4 step 4).
    const auto origin = world.TorsoPosition();
    const bool drift_every_step = s.settle_drift_check() == v1::SETTLE_DRIFT_EVERY_STEP;
    StillnessCounter stillness(origin, s.settle_stable_tolerance(), s.settle_stable_steps());
    bool torso_on_ground = previous.torso_touched_ground;
    for (std::uint32_t i = 0; i < s.settle_max_steps(); ++i) {
      const StepOutcome out = world.Step(targets, dt);
      ++steps;
      if (!(finite = out.finite)) break;
      torso_on_ground = out.torso_touched_ground;
      const auto position = world.TorsoPosition();
      if (drift_every_step && DriftedTooFar(origin, position, s.settle_max_drift())) {
        Kill(result, v1::DEATH_REASON_SETTLE_DRIFT,
             "torso drifted more than " + std::to_string(s.settle_max_drift()) + " m while settling");
        break;
      }
      if (stillness.Observe(position)) break;
    }
    const auto settled = world.TorsoPosition();
    if (finite && !drift_every_step && DriftedTooFar(origin, settled, s.settle_max_drift()))
      Kill(result, v1::DEATH_REASON_SETTLE_DRIFT,
           "torso moved more than " + std::to_string(s.settle_max_drift()) + " m along an axis while settling");
    if (finite && !result.dead() && s.flip_check_steps() > 0) {
      const FlipCheckOutcome flip = RunFlipCheck(world, torso_on_ground, s.flip_check_steps(), dt);
      steps += flip.steps;
      finite = flip.finite;
      if (flip.finite && flip.flipped)
        Kill(result, v1::DEATH_REASON_FLIPPED, "the torso touched the ground in the flip check after settling");
    }
    result.set_x(settled[0]);
    result.set_y(settled[1]);
  } else if (finite) {
    // Stopped at a death: where the torso was then.
    const auto p = world.TorsoPosition();
    result.set_x(p[0]);
    result.set_y(p[1]);
  }

  result.set_physics_steps(steps);
  result.set_contact_rows_recorded(recorded);
  result.set_contacts(std::move(packed));
  if (!finite) {
    // The dead flag ranks it; no position of a diverged simulation means anything, so report 0.
    result.set_dead(false);
    Kill(result, v1::DEATH_REASON_NON_FINITE, "the simulation produced a non-finite or runaway value");
    result.set_x(0);
    result.set_y(0);
  }
}

}  // namespace

void ValidateTask(const v1::EvaluationTask& task) {
  try {
    ValidateSimulationSettings(task.settings());
  } catch (const InvalidSettings& e) {
    throw InvalidTask(std::string("invalid task: ") + e.what());
  }
  std::set<std::uint32_t> seen;
  for (std::uint32_t leg : task.removed_legs()) {
    if (leg >= static_cast<std::uint32_t>(kLegs))
      throw InvalidTask("invalid task: removed leg " + std::to_string(leg) + " is not in 0..5");
    if (!seen.insert(leg).second)
      throw InvalidTask("invalid task: removed leg " + std::to_string(leg) + " is listed twice");
  }
}

v1::EvaluationResult Evaluate(const v1::EvaluationTask& task, StartStateCache& start_states, TraceSink* trace,
                              PhysicsTimers* timers) {
  ValidateTask(task);
  ValidateGenome(task.genome());
  EnsureOdeInitialized();

  const auto& s = task.settings();
  v1::EvaluationResult result;
  result.set_task_id(task.task_id());
  result.set_seed(task.seed());
  result.set_contact_rows(static_cast<std::uint32_t>(ControlSteps(s)));
  result.set_contact_legs(kLegs);

  const RobotState* start = nullptr;
  try {
    start = &start_states.Get(s, RemovedLegs(task));
  } catch (const OdeError& e) {
    throw InvalidTask(std::string("invalid task: the settings do not give a stable start pose (") + e.what() + ")");
  }
  // ODE's process-global seed (used by QuickStep's constraint shuffling) is part of the task, so
  // a result never depends on what this process simulated before.
  dRandSetSeed(static_cast<unsigned long>(task.seed()));
  try {
    Simulate(task, *start, result, trace, timers);
  } catch (const OdeError& e) {
    result.set_dead(false);
    Kill(result, v1::DEATH_REASON_NON_FINITE, e.what());
    result.set_x(0);
    result.set_y(0);
    result.set_contacts(std::string(PackedBytes(result.contact_rows() * kLegs), '\0'));
  }
  result.set_forward_displacement(result.y());
  result.set_angle_degrees(std::atan2(-result.x(), result.y()) * 180.0 / std::numbers::pi);
  return result;
}

}  // namespace evosig
