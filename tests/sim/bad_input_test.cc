#include <gtest/gtest.h>
#include <ode/ode.h>

#include <cmath>
#include <fstream>
#include <functional>

#include "common/genome/validate.h"
#include "common/sim/ode_runtime.h"
#include "tests/support/run_command.h"
#include "tests/support/sim_fixtures.h"

namespace evosig::sim {
namespace {

using testing::TaskFor;
using testing::TripodGenome;

template <typename E>
void ExpectThrowsWith(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    FAIL() << "no exception; expected one containing: " << fragment;
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(BadInput, InvalidGenomeIsRejectedBeforeSimulating) {
  auto task = TaskFor(TripodGenome());
  task.mutable_genome()->set_direct_genes(3, -0.2);
  StartStateCache cache;
  ExpectThrowsWith<genome::InvalidGenome>([&] { eval::Evaluate(task, cache); }, "direct gene 3");
}

TEST(BadInput, InvalidTasksNameTheProblem) {
  StartStateCache cache;
  auto leg = TaskFor(TripodGenome(), {7});
  ExpectThrowsWith<eval::InvalidTask>([&] { eval::Evaluate(leg, cache); }, "removed leg 7");
  auto twice = TaskFor(TripodGenome(), {2, 2});
  ExpectThrowsWith<eval::InvalidTask>([&] { eval::Evaluate(twice, cache); }, "listed twice");
  auto missing = TaskFor(TripodGenome());
  missing.mutable_settings()->clear_friction_mu();
  ExpectThrowsWith<eval::InvalidTask>([&] { eval::Evaluate(missing, cache); }, "'friction_mu' is missing");
  auto nan = TaskFor(TripodGenome());
  nan.mutable_settings()->set_servo_gain(std::nan(""));
  ExpectThrowsWith<eval::InvalidTask>([&] { eval::Evaluate(nan, cache); }, "'servo_gain' is not finite");
  auto negative = TaskFor(TripodGenome());
  negative.mutable_settings()->set_torso_mass(-1);
  ExpectThrowsWith<eval::InvalidTask>([&] { eval::Evaluate(negative, cache); }, "'torso_mass' must be > 0");
}

TEST(BadInput, UnstableStartPoseIsAnInvalidTask) {
  auto task = TaskFor(TripodGenome());
  task.mutable_settings()->set_servo_gain(1e9);
  task.mutable_settings()->set_servo_max_velocity(1e9);
  task.mutable_settings()->set_servo_max_torque(1e9);
  task.mutable_settings()->set_drop_step(0.2);
  StartStateCache cache;
  ExpectThrowsWith<eval::InvalidTask>([&] { eval::Evaluate(task, cache); }, "stable start pose");
}

TEST(BadInput, BlownUpSimulationIsDeadNonFiniteAndTheNextEvaluationIsNormal) {
  StartStateCache cache;
  const auto normal = eval::Evaluate(TaskFor(TripodGenome()), cache);
  auto task = TaskFor(TripodGenome());
  task.mutable_settings()->set_control_step(0.3);
  const auto r = eval::Evaluate(task, cache);
  EXPECT_TRUE(r.dead());
  EXPECT_EQ(r.death_reason(), v1::DEATH_REASON_NON_FINITE);
  EXPECT_EQ(r.x(), 0.0);
  EXPECT_TRUE(std::isfinite(r.angle_degrees()));
  const auto again = eval::Evaluate(TaskFor(TripodGenome()), cache);
  EXPECT_EQ(again.SerializeAsString(), normal.SerializeAsString());
}

TEST(BadInput, OdeInternalAssertionsBecomeExceptionsNotAborts) {
  EnsureOdeInitialized();
  dVector3 zero = {0, 0, 0};
  ExpectThrowsWith<OdeError>([&] { dNormalize3(zero); }, "ODE internal error");
  dWorldID world = dWorldCreate();
  dBodyID body = dBodyCreate(world);
  dMass mass;
  ExpectThrowsWith<OdeError>(
      [&] {
        dMassSetSphereTotal(&mass, -1.0, 0.1);
        dBodySetMass(body, &mass);
      },
      "dMassCheck");
  dWorldDestroy(world);
  // The process lives on and still simulates correctly.
  StartStateCache cache;
  EXPECT_GT(eval::Evaluate(TaskFor(TripodGenome()), cache).forward_displacement(), 0.4);
}

TEST(BadInput, WorkerCommandLineReportsBadFilesClearly) {
  const std::string bin = EVOSIG_WORKER_BIN;
  const std::string bad = ::testing::TempDir() + "/bad_genome.json";
  { std::ofstream(bad) << "{\"encoding\": \"ENCODING_DIRECT\", \"direct_genes\": [0.1, 0.2]}"; }
  auto r = testing::RunCommand(bin + " eval --genome " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("needs 23 genes, got 2"), std::string::npos) << r.output;

  { std::ofstream(bad) << "{\"encoding\": \"ENCODING_DIRECT\", \"direct_genes\": [0.1, "; }
  r = testing::RunCommand(bin + " eval --genome " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("not a valid evosig.v1.Genome"), std::string::npos) << r.output;

  r = testing::RunCommand(bin + " eval --encoding direct --random-genome --damage 9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("leg 9"), std::string::npos) << r.output;

  r = testing::RunCommand(bin + " eval --encoding direct");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--random-genome"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace evosig::sim
