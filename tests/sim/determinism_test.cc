#include <gtest/gtest.h>

#include "tests/support/run_command.h"
#include "tests/support/sim_fixtures.h"

namespace evosig::sim {
namespace {

using testing::TaskFor;

std::string Bytes(const v1::EvaluationResult& r) {
  std::string out;
  google::protobuf::io::StringOutputStream stream(&out);
  google::protobuf::io::CodedOutputStream coded(&stream);
  coded.SetSerializationDeterministic(true);
  r.SerializeToCodedStream(&coded);
  return out;
}

TEST(Determinism, SameTaskGivesIdenticalResultAfterManyOtherEvaluations) {
  random::Rng rng(31);
  std::vector<v1::EvaluationTask> tasks;
  for (auto e : genome::AllEncodings()) tasks.push_back(TaskFor(genome::RandomGenome(e, rng)));
  tasks.push_back(TaskFor(testing::TripodGenome(), {1, 4}));

  StartStateCache cache;
  std::vector<std::string> first;
  for (const auto& t : tasks) first.push_back(Bytes(eval::Evaluate(t, cache)));
  // Many unrelated evaluations (other genomes, other damage, QuickStep) in between.
  for (int i = 0; i < 60; ++i) {
    auto other = TaskFor(genome::RandomGenome(genome::AllEncodings()[i % 5], rng),
                         i % 3 ? std::vector<std::uint32_t>{} : std::vector<std::uint32_t>{1, 3});
    if (i % 7 == 0) other.mutable_settings()->set_stepper(v1::STEPPER_QUICK_STEP);
    other.set_seed(i);
    eval::Evaluate(other, cache);
  }
  StartStateCache fresh;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    EXPECT_EQ(Bytes(eval::Evaluate(tasks[i], cache)), first[i]) << "task " << i << " with the warm cache";
    EXPECT_EQ(Bytes(eval::Evaluate(tasks[i], fresh)), first[i]) << "task " << i << " with a fresh cache";
  }
}

// What makes evaluation reuse exact (master/scheduling/evaluation_reuse.h): under dWorldStep the task
// seed reaches nothing, so two tasks that differ only in their seed have the same result.
TEST(Determinism, UnderWorldStepTheSeedChangesNothing) {
  random::Rng rng(33);
  std::vector<v1::EvaluationTask> tasks;
  for (auto e : genome::AllEncodings()) tasks.push_back(TaskFor(genome::RandomGenome(e, rng)));
  tasks.push_back(TaskFor(testing::TripodGenome()));
  tasks.push_back(TaskFor(testing::TripodGenome(), {1, 4}));
  StartStateCache cache;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    ASSERT_EQ(tasks[i].settings().stepper(), v1::STEPPER_WORLD_STEP);
    // The result records its task's seed (for replay); everything else must not depend on it.
    const auto without_seed = [&](const v1::EvaluationTask& task) {
      v1::EvaluationResult r = eval::Evaluate(task, cache);
      EXPECT_EQ(r.seed(), task.seed());
      r.clear_seed();
      return Bytes(r);
    };
    const std::string first = without_seed(tasks[i]);
    for (std::uint64_t seed : {2ULL, 987654321ULL, 0xfedcba9876543210ULL}) {
      tasks[i].set_seed(seed);
      EXPECT_EQ(without_seed(tasks[i]), first) << "task " << i << " with seed " << seed;
    }
  }
}

TEST(Determinism, QuickStepIsReproducibleBecauseOdeIsSeededPerTask) {
  random::Rng rng(32);
  auto task = TaskFor(genome::RandomGenome(v1::ENCODING_SUPG, rng));
  task.mutable_settings()->set_stepper(v1::STEPPER_QUICK_STEP);
  StartStateCache cache;
  const std::string a = Bytes(eval::Evaluate(task, cache));
  eval::Evaluate(TaskFor(genome::RandomGenome(v1::ENCODING_ANN, rng)), cache);
  EXPECT_EQ(Bytes(eval::Evaluate(task, cache)), a);
}

TEST(Determinism, AnotherProcessGivesTheSameResult) {
  random::Rng rng(33);
  for (auto e : genome::AllEncodings()) {
    const v1::Genome genome = genome::RandomGenome(e, rng);
    const std::string path = ::testing::TempDir() + "/determinism_" + std::string(genome::EncodingName(e)) + ".json";
    util::WriteJsonFile(path, genome);
    auto task = TaskFor(genome, {1});
    task.set_task_id(0);
    task.set_seed(5);
    StartStateCache cache;
    const auto local = eval::Evaluate(task, cache);
    const auto run =
        testing::RunCommand(std::string(EVOSIG_WORKER_BIN) + " eval --genome " + path + " --damage 1 --seed 5");
    ASSERT_EQ(run.exit_code, 0) << run.output;
    v1::EvaluationResult remote;
    util::ParseJson(run.output, remote, "worker output");
    EXPECT_EQ(Bytes(remote), Bytes(local)) << genome::EncodingName(e);
  }
}

}  // namespace
}  // namespace evosig::sim
