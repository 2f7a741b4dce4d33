#include "common/eval/evaluate.h"

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <set>

#include "common/control/controller.h"
#include "common/genome/validate.h"
#include "common/sim/flip_check.h"
#include "common/sim/ode_runtime.h"
#include "common/sim/settings.h"
#include "common/sim/stillness.h"
#include "common/util/contact_bits.h"

namespace evosig::eval {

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

TraceSample Sample(double t, const control::JointTargets& targets, const sim::HexapodWorld& world,
                   const control::FootContacts& contacts) {
  TraceSample s;
  s.time = t;
  for (int leg = 0; leg < control::kLegs; ++leg) {
    const double joint_targets[3] = {targets[leg][0], targets[leg][1], -targets[leg][1]};
    for (int j = 0; j < sim::kJointsPerLeg; ++j) {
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

void KillOnContactFlags(v1::EvaluationResult& result, const sim::StepOutcome& flags, double t) {
  if (flags.torso_touched_ground)
    Kill(result, v1::DEATH_REASON_TORSO_CONTACT, "torso touched the ground at t = " + std::to_string(t));
  if (flags.legs_touched) Kill(result, v1::DEATH_REASON_LEG_COLLISION, "two legs touched at t = " + std::to_string(t));
}

bool DriftedTooFar(const std::array<double, 3>& from, const std::array<double, 3>& to, double limit) {
  for (int axis = 0; axis < 3; ++axis)
    if (std::abs(to[axis] - from[axis]) > limit) return true;
  return false;
}

// One evaluation's physics on a world restored to the start state, phase by phase: the gait run,
// the settling, the flip check, the report (protocol §1.4 as the authors' Simu::_make_robot_init
// does it; each difference is a setting, docs/fidelity.md). Fills position, death and contacts of
// the result; may throw OdeError.
class Simulation {
 public:
  Simulation(const v1::EvaluationTask& task, const sim::RobotState& start, v1::EvaluationResult& result,
             TraceSink* trace, sim::PhysicsTimers* timers)
      : task_(task),
        s_(task.settings()),
        result_(result),
        trace_(trace),
        world_(s_, RemovedLegs(task)),
        rows_(sim::ControlSteps(s_)),
        dt_(s_.control_step()),
        rows_before_step_(s_.contact_rows() == v1::CONTACT_ROWS_BEFORE_STEP),
        packed_(util::PackedBytes(static_cast<std::size_t>(rows_) * control::kLegs), '\0') {
    world_.set_timers(timers);
    world_.Restore(start, s_.start_at_rest());
    controller_ = control::Develop(task.genome(), s_);
    controller_->Reset();
    // BEFORE_STEP: row k, the death tests and the controller at step k all read the flags of
    // physics step k - 1; at k = 0 those of a fresh world, where nothing touches yet (the authors'
    // robot is cloned into a new environment for every evaluation).
    contacts_ = rows_before_step_ ? control::FootContacts{} : start.contacts;
  }

  void Run() {
    RunGait();
    if (finite_ && !stopped_) {
      const auto settled = Settle();
      if (finite_ && !result_.dead() && s_.flip_check_steps() > 0) CheckFlip();
      result_.set_x(settled[0]);
      result_.set_y(settled[1]);
    } else if (finite_) {
      // Stopped at a death: where the torso was then.
      const auto p = world_.TorsoPosition();
      result_.set_x(p[0]);
      result_.set_y(p[1]);
    }
    Report();
  }

 private:
  // The controller drives the robot for `rows_` control steps; each step's contacts become a row.
  void RunGait() {
    if (s_.controller_warmup_call()) CallController(0.0);
    for (int k = 0; k < rows_; ++k) {
      const double t = k * dt_;
      CallController(t);
      if (rows_before_step_) {
        KillOnContactFlags(result_, previous_, t - dt_);
        if (result_.dead() && s_.stop_at_death()) {
          stopped_ = true;
          return;
        }
        RecordRow(k);
      }
      const sim::StepOutcome out = world_.Step(targets_, dt_);
      ++steps_;
      if (!(finite_ = out.finite)) return;
      contacts_ = out.feet;
      previous_ = out;
      if (!rows_before_step_) {
        RecordRow(k);
        KillOnContactFlags(result_, out, t);
      }
      if (trace_) trace_->OnControlStep(Sample(t, targets_, world_, contacts_));
      if (!rows_before_step_ && result_.dead() && s_.stop_at_death()) {
        stopped_ = true;
        return;
      }
    }
  }

  // Post-run settling with the last targets held (protocol §1.4 step 4); the settled position.
  std::array<double, 3> Settle() {
    const auto origin = world_.TorsoPosition();
    const bool drift_every_step = s_.settle_drift_check() == v1::SETTLE_DRIFT_EVERY_STEP;
    sim::StillnessCounter stillness(origin, s_.settle_stable_tolerance(), s_.settle_stable_steps());
    torso_on_ground_ = previous_.torso_touched_ground;
    for (std::uint32_t i = 0; i < s_.settle_max_steps(); ++i) {
      const sim::StepOutcome out = world_.Step(targets_, dt_);
      ++steps_;
      if (!(finite_ = out.finite)) break;
      torso_on_ground_ = out.torso_touched_ground;
      const auto position = world_.TorsoPosition();
      if (drift_every_step && DriftedTooFar(origin, position, s_.settle_max_drift())) {
        Kill(result_, v1::DEATH_REASON_SETTLE_DRIFT,
             "torso drifted more than " + std::to_string(s_.settle_max_drift()) + " m while settling");
        break;
      }
      if (stillness.Observe(position)) break;
    }
    const auto settled = world_.TorsoPosition();
    if (finite_ && !drift_every_step && DriftedTooFar(origin, settled, s_.settle_max_drift()))
      Kill(result_, v1::DEATH_REASON_SETTLE_DRIFT,
           "torso moved more than " + std::to_string(s_.settle_max_drift()) + " m along an axis while settling");
    return settled;
  }

  void CheckFlip() {
    const sim::FlipCheckOutcome flip = sim::RunFlipCheck(world_, torso_on_ground_, s_.flip_check_steps(), dt_);
    steps_ += flip.steps;
    finite_ = flip.finite;
    if (flip.finite && flip.flipped)
      Kill(result_, v1::DEATH_REASON_FLIPPED, "the torso touched the ground in the flip check after settling");
  }

  void Report() {
    result_.set_physics_steps(steps_);
    result_.set_contact_rows_recorded(recorded_);
    result_.set_contacts(std::move(packed_));
    if (!finite_) {
      // The dead flag ranks it; no position of a diverged simulation means anything, so report 0.
      result_.set_dead(false);
      Kill(result_, v1::DEATH_REASON_NON_FINITE, "the simulation produced a non-finite or runaway value");
      result_.set_x(0);
      result_.set_y(0);
    }
  }

  void CallController(double t) {
    controller_->Step(t, contacts_, targets_);
    if (task_.record_joint_targets())
      for (const auto& leg : targets_) {
        result_.add_joint_targets(leg[0]);
        result_.add_joint_targets(leg[1]);
        result_.add_joint_targets(-leg[1]);
      }
  }

  void RecordRow(int k) {
    for (int leg = 0; leg < control::kLegs; ++leg)
      if (contacts_[leg]) util::SetBit(packed_, static_cast<std::size_t>(k) * control::kLegs + leg);
    ++recorded_;
  }

  const v1::EvaluationTask& task_;
  const v1::SimulationSettings& s_;
  v1::EvaluationResult& result_;
  TraceSink* trace_;
  sim::HexapodWorld world_;
  std::unique_ptr<control::Controller> controller_;
  const int rows_;
  const double dt_;
  const bool rows_before_step_;
  std::string packed_;
  control::FootContacts contacts_{};
  sim::StepOutcome previous_;  // flags of the last physics step; none before the first
  control::JointTargets targets_{};
  std::uint32_t steps_ = 0, recorded_ = 0;
  bool finite_ = true, stopped_ = false, torso_on_ground_ = false;
};

}  // namespace

void ValidateTask(const v1::EvaluationTask& task) {
  try {
    sim::ValidateSimulationSettings(task.settings());
  } catch (const sim::InvalidSettings& e) {
    throw InvalidTask(std::string("invalid task: ") + e.what());
  }
  std::set<std::uint32_t> seen;
  for (std::uint32_t leg : task.removed_legs()) {
    if (leg >= static_cast<std::uint32_t>(control::kLegs))
      throw InvalidTask("invalid task: removed leg " + std::to_string(leg) + " is not in 0..5");
    if (!seen.insert(leg).second)
      throw InvalidTask("invalid task: removed leg " + std::to_string(leg) + " is listed twice");
  }
}

v1::EvaluationResult Evaluate(const v1::EvaluationTask& task, sim::StartStateCache& start_states, TraceSink* trace,
                              sim::PhysicsTimers* timers) {
  ValidateTask(task);
  genome::ValidateGenome(task.genome());
  sim::EnsureOdeInitialized();

  const auto& s = task.settings();
  v1::EvaluationResult result;
  result.set_task_id(task.task_id());
  result.set_seed(task.seed());
  result.set_contact_rows(static_cast<std::uint32_t>(sim::ControlSteps(s)));
  result.set_contact_legs(control::kLegs);

  const sim::RobotState* start = nullptr;
  try {
    start = &start_states.Get(s, RemovedLegs(task));
  } catch (const sim::OdeError& e) {
    throw InvalidTask(std::string("invalid task: the settings do not give a stable start pose (") + e.what() + ")");
  }
  // ODE's process-global seed (used by QuickStep's constraint shuffling) is part of the task, so
  // a result never depends on what this process simulated before.
  dRandSetSeed(static_cast<unsigned long>(task.seed()));
  try {
    Simulation(task, *start, result, trace, timers).Run();
  } catch (const sim::OdeError& e) {
    result.set_dead(false);
    Kill(result, v1::DEATH_REASON_NON_FINITE, e.what());
    result.set_x(0);
    result.set_y(0);
    result.set_contacts(std::string(util::PackedBytes(result.contact_rows() * control::kLegs), '\0'));
  }
  result.set_forward_displacement(result.y());
  result.set_angle_degrees(std::atan2(-result.x(), result.y()) * 180.0 / std::numbers::pi);
  return result;
}

}  // namespace evosig::eval
