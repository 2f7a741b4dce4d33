// The Checkpointer with a Scheduler of fake jobs (no worker: a checkpoint only asks the jobs for
// their state), read back with checkpoint_file.h.
#include "master/run/checkpointer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "common/sim/settings.h"
#include "common/transport/protocol.h"
#include "master/checkpoint/checkpoint_file.h"
#include "tests/support/fake_evaluator.h"
#include "tests/support/fake_job.h"

namespace evosig::run {
namespace {

using testing::FakeJob;

class CheckpointerTest : public ::testing::Test {
 protected:
  CheckpointerTest() {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("checkpointer_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    config_.set_seed(5);
    *config_.mutable_simulation() = sim::DefaultSimulationSettings();
    auto* c = config_.mutable_checkpoint();
    c->set_interval_seconds(3600);
    c->set_interval_batches(0);
    c->set_keep(10);
  }
  ~CheckpointerTest() override { std::filesystem::remove_all(dir_); }

  scheduling::Scheduler& MakeScheduler() {
    scheduler_ = std::make_unique<scheduling::Scheduler>(evaluator_, config_, 1);
    scheduler_->Add(std::make_unique<FakeJob>(3, 2, 5));
    scheduler_->Add(std::make_unique<FakeJob>(4, 2, 5));
    return *scheduler_;
  }
  std::vector<std::string> Files() const {
    std::vector<std::string> names;
    if (!std::filesystem::exists(dir_ / "checkpoint")) return names;
    for (const auto& e : std::filesystem::directory_iterator(dir_ / "checkpoint")) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  static scheduling::SchedulerProgress AfterBatches(std::uint64_t batches) {
    scheduling::SchedulerProgress p;
    p.batches_done = batches;
    return p;
  }

  testing::FakeEvaluator evaluator_{
      [](const testing::Held&) { return std::vector<std::size_t>{}; }};  // answers nothing
  v1::ExperimentConfig config_;
  std::unique_ptr<scheduling::Scheduler> scheduler_;
  std::filesystem::path dir_;
};

TEST_F(CheckpointerTest, WritesAfterEveryIntervalBatchesCompletedBatches) {
  config_.mutable_checkpoint()->set_interval_batches(2);
  scheduling::Scheduler& scheduler = MakeScheduler();
  Checkpointer checkpointer(dir_, config_, nullptr);
  checkpointer.MaybeWrite(scheduler, AfterBatches(0));
  checkpointer.MaybeWrite(scheduler, AfterBatches(1));
  EXPECT_TRUE(Files().empty());
  checkpointer.MaybeWrite(scheduler, AfterBatches(2));
  EXPECT_EQ(Files(), std::vector<std::string>{"ckpt-0000000000.pb"});
  checkpointer.MaybeWrite(scheduler, AfterBatches(3));  // one batch since the last checkpoint
  EXPECT_EQ(Files().size(), 1u);
  checkpointer.MaybeWrite(scheduler, AfterBatches(4));
  EXPECT_EQ(Files(), (std::vector<std::string>{"ckpt-0000000000.pb", "ckpt-0000000001.pb"}));
}

TEST_F(CheckpointerTest, WritesOnceIntervalSecondsHavePassedAndNotBefore) {
  config_.mutable_checkpoint()->set_interval_seconds(0.05);
  scheduling::Scheduler& scheduler = MakeScheduler();
  const auto created = std::chrono::steady_clock::now();
  Checkpointer checkpointer(dir_, config_, nullptr);
  // Asked over and over, as the runner does between scheduler turns, until it writes.
  const auto bound = created + std::chrono::seconds(10);
  while (Files().empty() && std::chrono::steady_clock::now() < bound) {
    checkpointer.MaybeWrite(scheduler, AfterBatches(0));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(Files().size(), 1u);
  EXPECT_GE(std::chrono::steady_clock::now() - created, std::chrono::milliseconds(50));
}

TEST_F(CheckpointerTest, TheCheckpointHoldsTheConfigEveryJobsStateAndTheProgress) {
  scheduling::Scheduler& scheduler = MakeScheduler();
  Checkpointer checkpointer(dir_, config_, nullptr);
  scheduling::SchedulerProgress progress;
  progress.evaluations_done = 17;
  progress.evaluations_failed = 2;
  checkpointer.Write(scheduler, progress);
  const auto c = checkpoint::LoadNewestCheckpoint(dir_ / "checkpoint");
  EXPECT_EQ(c.format_version(), checkpoint::kCheckpointFormatVersion);
  EXPECT_EQ(c.build_id(), transport::BuildId());
  EXPECT_EQ(c.sequence(), 0u);
  EXPECT_EQ(c.config().SerializeAsString(), config_.SerializeAsString());
  ASSERT_EQ(c.jobs_size(), 2);  // in the scheduler's order, each as the job saved itself
  EXPECT_EQ(c.jobs(0).replicate(), 3u);
  EXPECT_EQ(c.jobs(1).replicate(), 4u);
  EXPECT_TRUE(c.jobs(0).has_evolution());
  EXPECT_EQ(c.evaluations_done(), 17u);
  EXPECT_EQ(c.evaluations_failed(), 2u);
  EXPECT_GE(c.elapsed_seconds(), 0.0);
}

TEST_F(CheckpointerTest, AResumedRunContinuesTheSequenceAndTheElapsedTime) {
  scheduling::Scheduler& scheduler = MakeScheduler();
  v1::Checkpoint previous;
  previous.set_sequence(41);
  previous.set_elapsed_seconds(1000);
  Checkpointer checkpointer(dir_, config_, &previous);
  checkpointer.Write(scheduler, {});
  EXPECT_EQ(Files(), std::vector<std::string>{"ckpt-0000000042.pb"});
  const auto c = checkpoint::LoadNewestCheckpoint(dir_ / "checkpoint");
  EXPECT_EQ(c.sequence(), 42u);
  EXPECT_GE(c.elapsed_seconds(), 1000.0);
}

TEST_F(CheckpointerTest, KeepsOnlyTheNewestKCheckpoints) {
  config_.mutable_checkpoint()->set_keep(2);
  scheduling::Scheduler& scheduler = MakeScheduler();
  Checkpointer checkpointer(dir_, config_, nullptr);
  for (int i = 0; i < 5; ++i) checkpointer.Write(scheduler, {});
  EXPECT_EQ(Files(), (std::vector<std::string>{"ckpt-0000000003.pb", "ckpt-0000000004.pb"}));  // and no .tmp
  EXPECT_EQ(checkpoint::LoadNewestCheckpoint(dir_ / "checkpoint").sequence(), 4u);
}

}  // namespace
}  // namespace evosig::run
