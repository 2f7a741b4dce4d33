// The worker's evaluator thread on its own: tasks in over the inproc pipe, outcomes back, a bad
// task answered with a failure instead of a crash, an empty frame ends it.
#include "worker/evaluator_thread.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "common/genome/random_genome.h"
#include "common/sim/settings.h"
#include "proto/wire.pb.h"

namespace evosig::worker {
namespace {

v1::TaskOutcome Exchange(zmq::socket_t& pipe, const std::string& bytes) {
  pipe.send(zmq::buffer(bytes), zmq::send_flags::none);
  zmq::message_t reply;
  EXPECT_TRUE(pipe.recv(reply));
  v1::TaskOutcome outcome;
  EXPECT_TRUE(outcome.ParseFromArray(reply.data(), static_cast<int>(reply.size())));
  return outcome;
}

TEST(EvaluatorThread, EvaluatesTasksAnswersBadOnesWithAFailureAndStopsOnAnEmptyFrame) {
  zmq::context_t context;
  zmq::socket_t pipe(context, zmq::socket_type::pair);
  pipe.bind(kEvaluatorPipe);  // inproc: bind before the evaluator connects
  std::atomic<bool> stop{false};
  std::thread evaluator([&] { RunEvaluator(context, stop, EvaluatorMode::kPhysics); });

  random::Rng rng(6);
  v1::EvaluationTask task;
  task.set_task_id(5);
  *task.mutable_genome() = genome::RandomGenome(v1::ENCODING_SUPG, rng);
  *task.mutable_settings() = sim::DefaultSimulationSettings();
  task.set_seed(1);
  const auto good = Exchange(pipe, task.SerializeAsString());
  ASSERT_TRUE(good.has_result());
  EXPECT_EQ(good.result().task_id(), 5u);
  EXPECT_EQ(good.result().contact_rows(), 334u);
  EXPECT_GT(good.wall_seconds(), 0.0);

  const auto unparsable = Exchange(pipe, std::string("\xff\xff\xff\x0f", 4));
  ASSERT_TRUE(unparsable.has_failure());
  EXPECT_NE(unparsable.failure().message().find("could not parse"), std::string::npos);

  task.mutable_settings()->clear_control_step();  // an incomplete task: refused, the thread lives on
  task.set_task_id(6);
  const auto invalid = Exchange(pipe, task.SerializeAsString());
  ASSERT_TRUE(invalid.has_failure());
  EXPECT_EQ(invalid.failure().task_id(), 6u);
  EXPECT_NE(invalid.failure().message().find("control_step"), std::string::npos) << invalid.failure().message();

  pipe.send(zmq::message_t(), zmq::send_flags::none);  // the empty frame: stop
  evaluator.join();
}

}  // namespace
}  // namespace evosig::worker
