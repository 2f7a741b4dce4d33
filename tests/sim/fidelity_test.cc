// Each behaviour of the authors' evaluation that evosig reproduces by default, against its option
// (docs/fidelity.md).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/control/controller.h"
#include "common/sim/flip_check.h"
#include "common/sim/hexapod_world.h"
#include "common/sim/ode_runtime.h"
#include "common/sim/start_state.h"
#include "common/util/contact_bits.h"
#include "tests/support/sim_fixtures.h"

namespace evosig::sim {
namespace {

using testing::StillGenome;
using testing::TaskFor;
using testing::TripodGenome;

bool Contact(const v1::EvaluationResult& r, int t, int leg) {
  return util::GetBit(r.contacts(), static_cast<std::size_t>(t) * 6 + leg);
}

TEST(Fidelity, TheSettledStateCarriesTheStaleServoOffsetOfItsLastDropStep) {
  const auto s = DefaultSimulationSettings();
  StartStateCache cache;
  const RobotState& settled = cache.Get(s, {1});
  // The drop stops while the servos still close at ~0.02 rad/s: the angle at the start of the last
  // 1 ms step differs from the final one by ~2e-5 rad on s2 and s3, almost nothing on s1.
  double largest = 0;
  for (int leg = 0; leg < 6; ++leg)
    for (int j = 0; j < 3; ++j) {
      largest = std::max(largest, std::abs(settled.servo_angle_bias[leg][j]));
      EXPECT_LT(std::abs(settled.servo_angle_bias[leg][j]), 1e-3);
    }
  EXPECT_GT(largest, 1e-7);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(settled.servo_angle_bias[1][j], 0.0);  // removed leg
}

TEST(Fidelity, RunsStartAtRestOrWithTheSettledVelocities) {
  StartStateCache cache;
  auto task = TaskFor(TripodGenome());
  const auto at_rest = eval::Evaluate(task, cache);
  task.mutable_settings()->set_start_at_rest(false);
  const auto moving = eval::Evaluate(task, cache);
  ASSERT_FALSE(at_rest.dead());
  ASSERT_FALSE(moving.dead());
  // The settled velocities are tiny, so the walk is the same to well under a millimetre but not bit for bit.
  EXPECT_NE(at_rest.y(), moving.y());
  EXPECT_NEAR(at_rest.y(), moving.y(), 1e-3);
  const RobotState& settled = cache.Get(task.settings(), {});
  HexapodWorld world(task.settings(), {});
  world.Restore(settled, true);
  const RobotState restored = world.Capture({});
  for (const auto& b : restored.bodies)
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(b.linear_velocity[i], 0.0);
      EXPECT_EQ(b.angular_velocity[i], 0.0);
    }
}

// A single joint's step response, in zero gravity with the robot in the air (no contacts): the
// hinge motor makes the joint's velocity over step k equal to the commanded one, so the angles
// show which angle the servo law read.
std::vector<double> StepResponse(v1::ServoAngle source) {
  EnsureOdeInitialized();
  auto s = DefaultSimulationSettings();
  s.set_gravity(0.0);
  s.set_servo_angle(source);
  HexapodWorld world(s, {});
  control::JointTargets targets{};
  targets[0][0] = 0.3;  // leg 0, s1
  std::vector<double> angles = {world.JointAngle(0, 0)};
  for (int k = 0; k < 40; ++k) {
    world.Step(targets, s.control_step());
    angles.push_back(world.JointAngle(0, 0));
  }
  return angles;
}

double Commanded(double target, double angle) { return std::clamp(16.0 * (target - angle), -6.28, 6.28); }

TEST(Fidelity, StaleServoAngleFollowsTheDiscreteLawWithThePreviousAngle) {
  const auto stale = StepResponse(v1::SERVO_ANGLE_PREVIOUS_STEP);
  const auto current = StepResponse(v1::SERVO_ANGLE_CURRENT);
  const double dt = 0.015;
  // The motor row is slightly soft (constraint mixing), so velocities match to ~0.05 %; the two
  // laws differ by 16 (theta_k - theta_{k-1}), up to ~1 rad/s here.
  const double tolerance = 0.01;
  double largest_difference_of_laws = 0;
  for (std::size_t k = 0; k + 1 < stale.size(); ++k) {
    // theta_{k+1} - theta_k = dt * 16 (target - theta_{k-1}); the first step has no previous angle.
    const double read = k == 0 ? stale[0] : stale[k - 1];
    EXPECT_NEAR((stale[k + 1] - stale[k]) / dt, Commanded(0.3, read), tolerance) << "step " << k;
    EXPECT_NEAR((current[k + 1] - current[k]) / dt, Commanded(0.3, current[k]), tolerance) << "step " << k;
    largest_difference_of_laws =
        std::max(largest_difference_of_laws, std::abs(Commanded(0.3, read) - Commanded(0.3, stale[k])));
  }
  EXPECT_GT(largest_difference_of_laws, 50 * tolerance);
  // The error then shrinks per step by the slowest root of each law: z^2 - z + 16 dt = 0 gives 0.6
  // (time constant 29 ms) for the stale angle, z = 1 - 16 dt = 0.76 (55 ms) for the current one.
  auto ratio = [](const std::vector<double>& a, int k) { return (0.3 - a[k + 1]) / (0.3 - a[k]); };
  EXPECT_NEAR(ratio(stale, 8), 0.6, 0.01);
  EXPECT_NEAR(ratio(current, 8), 0.76, 0.01);
}

// Every body turned half a turn about the y axis through the torso centre, the torso lowered to
// `height`: the robot lies on its back with its legs in the air.
RobotState UpsideDown(const RobotState& upright, double height) {
  RobotState flipped = upright;
  const auto& centre = upright.bodies[0].position;
  for (auto& b : flipped.bodies) {
    const double dx = b.position[0] - centre[0], dz = b.position[2] - centre[2];
    b.position = {centre[0] - dx, b.position[1], height - dz};
    // q' = (0, 0, 1, 0) * q: the rotation by pi about y, applied after q.
    const auto q = b.quaternion;
    b.quaternion = {-q[2], q[3], q[0], -q[1]};
    b.linear_velocity = {0, 0, 0};
    b.angular_velocity = {0, 0, 0};
  }
  return flipped;
}

TEST(Fidelity, FlipCheckKillsARobotOnItsBackAndSparesOneOnItsFeet) {
  const auto s = DefaultSimulationSettings();
  StartStateCache cache;
  const RobotState& settled = cache.Get(s, {});
  {
    HexapodWorld world(s, {});
    world.Restore(settled);
    const auto outcome = RunFlipCheck(world, false, 25, s.control_step());
    EXPECT_FALSE(outcome.flipped);
    EXPECT_TRUE(outcome.finite);
    EXPECT_EQ(outcome.steps, 25u);
  }
  {
    HexapodWorld world(s, {});
    world.Restore(UpsideDown(settled, 0.05));  // the torso's lower face 3 cm above the ground
    const auto outcome = RunFlipCheck(world, false, 25, s.control_step());
    EXPECT_TRUE(outcome.flipped);
    EXPECT_LT(outcome.steps, 25u);
  }
  {
    // A torso already down before the check is flipped without a step.
    HexapodWorld world(s, {});
    world.Restore(settled);
    EXPECT_TRUE(RunFlipCheck(world, true, 25, s.control_step()).flipped);
    EXPECT_EQ(RunFlipCheck(world, true, 25, s.control_step()).steps, 0u);
  }
}

// Without its three right legs the robot drops onto its torso: dead at the first test.
v1::EvaluationTask TorsoDownTask() { return TaskFor(StillGenome(), {0, 1, 2}); }

TEST(Fidelity, StopAtDeathEndsTheSimulationAndKeepsOnlyTheRowsBeforeIt) {
  StartStateCache cache;
  auto task = TorsoDownTask();
  const auto stopped = eval::Evaluate(task, cache);
  ASSERT_TRUE(stopped.dead());
  EXPECT_EQ(stopped.death_reason(), v1::DEATH_REASON_TORSO_CONTACT);
  // Row 0 (a fresh world's flags) is recorded; the test at step 1 reads step 0's torso contact.
  EXPECT_EQ(stopped.contact_rows_recorded(), 1u);
  EXPECT_EQ(stopped.physics_steps(), 1u);
  EXPECT_EQ(stopped.contact_rows(), 334u);
  for (int t = 0; t < 334; ++t)
    for (int leg = 0; leg < 6; ++leg) ASSERT_FALSE(Contact(stopped, t, leg));

  task.mutable_settings()->set_stop_at_death(false);
  const auto continued = eval::Evaluate(task, cache);
  ASSERT_TRUE(continued.dead());
  EXPECT_EQ(continued.death_reason(), v1::DEATH_REASON_TORSO_CONTACT);
  EXPECT_EQ(continued.contact_rows_recorded(), 334u);
  EXPECT_GT(continued.physics_steps(), 334u);  // the run, then the settling
}

TEST(Fidelity, ContactRowsAfterEachStepHoldTheSettledPoseFromTheStart) {
  StartStateCache cache;
  auto task = TaskFor(StillGenome());
  task.mutable_settings()->set_contact_rows(v1::CONTACT_ROWS_AFTER_STEP);
  const auto after = eval::Evaluate(task, cache);
  const auto before = eval::Evaluate(TaskFor(StillGenome()), cache);
  for (int t = 0; t < 334; ++t)
    for (int leg = 0; leg < 6; ++leg) ASSERT_TRUE(Contact(after, t, leg)) << t;
  // Before each step: row 0 is empty and row t + 1 is row t of the other alignment.
  for (int leg = 0; leg < 6; ++leg) EXPECT_FALSE(Contact(before, 0, leg));
  for (int t = 0; t + 1 < 334; ++t)
    for (int leg = 0; leg < 6; ++leg) ASSERT_EQ(Contact(before, t + 1, leg), Contact(after, t, leg));
  EXPECT_EQ(before.contact_rows_recorded(), 334u);
  EXPECT_EQ(after.contact_rows_recorded(), 334u);
}

TEST(Fidelity, SettleDriftIsMeasuredAtTheEndOrAfterEveryStep) {
  // A drift limit nobody passes: every-step stops at the first settling step, at-end settles fully.
  StartStateCache cache;
  auto task = TaskFor(TripodGenome());
  task.mutable_settings()->set_settle_max_drift(1e-12);
  const auto at_end = eval::Evaluate(task, cache);
  task.mutable_settings()->set_settle_drift_check(v1::SETTLE_DRIFT_EVERY_STEP);
  const auto every_step = eval::Evaluate(task, cache);
  ASSERT_EQ(at_end.death_reason(), v1::DEATH_REASON_SETTLE_DRIFT);
  ASSERT_EQ(every_step.death_reason(), v1::DEATH_REASON_SETTLE_DRIFT);
  EXPECT_EQ(every_step.physics_steps(), 334u + 1u);
  EXPECT_GT(at_end.physics_steps(), 334u + 30u);  // settled: more than 30 still steps
  EXPECT_EQ(at_end.contact_rows_recorded(), 334u);
}

TEST(Fidelity, TheFlipCheckRunsAfterSettlingOfALivingRobot) {
  StartStateCache cache;
  auto task = TaskFor(TripodGenome());
  const auto with_check = eval::Evaluate(task, cache);
  task.mutable_settings()->set_flip_check_steps(0);
  const auto without = eval::Evaluate(task, cache);
  ASSERT_FALSE(with_check.dead()) << with_check.death_detail();
  EXPECT_EQ(with_check.physics_steps(), without.physics_steps() + 25u);
  EXPECT_EQ(with_check.x(), without.x());  // the position is the settled one, taken before the check
  EXPECT_EQ(with_check.y(), without.y());
}

// The ANN's targets of two successive calls at t = 0 (its inputs carry its previous outputs).
std::pair<control::JointTargets, control::JointTargets> TwoCallsAtZero(const v1::Genome& genome,
                                                                       const v1::SimulationSettings& s) {
  auto controller = control::Develop(genome, s);
  controller->Reset();
  std::pair<control::JointTargets, control::JointTargets> calls{};
  controller->Step(0.0, control::FootContacts{}, calls.first);
  controller->Step(0.0, control::FootContacts{}, calls.second);
  return calls;
}

TEST(Fidelity, TheWarmUpCallAdvancesTheAnnByOneCallBeforeTheRun) {
  // A random ANN whose second call differs from its first (a saturated one repeats itself).
  random::Rng rng(12);
  const auto settings = DefaultSimulationSettings();
  v1::Genome genome;
  std::pair<control::JointTargets, control::JointTargets> calls;
  do {
    genome = genome::RandomGenome(v1::ENCODING_ANN, rng);
    calls = TwoCallsAtZero(genome, settings);
  } while (calls.first == calls.second);
  auto task = TaskFor(genome);
  task.set_record_joint_targets(true);
  StartStateCache cache;
  const auto warm = eval::Evaluate(task, cache);
  task.mutable_settings()->set_controller_warmup_call(false);
  const auto cold = eval::Evaluate(task, cache);
  ASSERT_EQ(warm.joint_targets_size(), 335 * 18);
  ASSERT_EQ(cold.joint_targets_size(), 334 * 18);
  // Both start with the same call at t = 0; with the warm-up the second call at t = 0, made from the
  // ANN's own previous outputs, drives the first physics step.
  for (int leg = 0; leg < 6; ++leg)
    for (int j = 0; j < 2; ++j) {
      EXPECT_EQ(warm.joint_targets(3 * leg + j), calls.first[leg][j]);
      EXPECT_EQ(cold.joint_targets(3 * leg + j), calls.first[leg][j]);
      EXPECT_EQ(warm.joint_targets(18 + 3 * leg + j), calls.second[leg][j]);
    }
}

}  // namespace
}  // namespace evosig::sim
