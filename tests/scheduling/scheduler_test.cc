// The Scheduler over an in-process fake evaluator (tests/support/fake_evaluator.h), with fake jobs. The
// fake decides which tasks it holds to answer and in what order, so arrival order is the test's to
// choose; nothing waits a fixed time, and a run that never ends is stopped after kBound. The broker
// under a real scheduler is tested through the real binaries (tests/system).
#include "master/scheduling/scheduler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <numeric>
#include <set>

#include "common/sim/settings.h"
#include "common/util/contact_bits.h"
#include "tests/support/fake_evaluator.h"
#include "tests/support/fake_job.h"

namespace evosig::scheduling {
namespace {

using testing::FakeJob;
using testing::Held;
using testing::Policy;
using testing::TagOf;
using namespace std::chrono_literals;
constexpr auto kBound = 20s;  // only reached when a run would never finish

Policy AnswerAll() {
  return [](const Held& held) {
    std::vector<std::size_t> order(held.size());
    std::iota(order.begin(), order.end(), 0);
    return order;
  };
}
// Holds tasks until it has `n`, then answers them all in reverse order of arrival.
Policy HoldThenReverse(std::size_t n) {
  return [n](const Held& held) {
    if (held.size() < n) return std::vector<std::size_t>{};
    std::vector<std::size_t> order(held.size());
    std::iota(order.rbegin(), order.rend(), 0);
    return order;
  };
}
// Holds tasks until it has `n`, then answers them in the order 0, 3, 6, ... (mod n): the jobs interleaved.
Policy HoldThenInterleave(std::size_t n) {
  return [n](const Held& held) {
    if (held.size() < n) return std::vector<std::size_t>{};
    std::size_t stride = 3;
    while (std::gcd(stride, held.size()) != 1) ++stride;
    std::vector<std::size_t> order;
    for (std::size_t k = 0; k < held.size(); ++k) order.push_back(k * stride % held.size());
    return order;
  };
}

// The fake evaluator and the config the scheduler reads.
struct Rig {
  explicit Rig(Policy policy, std::function<bool(double)> fails = {}, std::uint32_t max_attempts = 3)
      : worker(std::move(policy), std::move(fails), max_attempts) {
    *config.mutable_simulation() = sim::DefaultSimulationSettings();
  }
  v1::ExperimentConfig config;
  testing::FakeEvaluator worker;
};

FakeJob* AddJob(Scheduler& scheduler, int id, std::size_t size, std::uint64_t batches) {
  auto job = std::make_unique<FakeJob>(id, size, batches);
  FakeJob* raw = job.get();
  scheduler.Add(std::move(job));
  return raw;
}

// Runs to the end; stops after kBound so that a scheduler that would hang fails instead.
Scheduler::Outcome RunBounded(Scheduler& scheduler,
                              const std::function<void(const SchedulerProgress&)>& each_turn = {}) {
  std::atomic<bool> stop{false};
  const auto until = std::chrono::steady_clock::now() + kBound;
  return scheduler.Run(
      stop, [](const SchedulerProgress&) {},
      [&](const SchedulerProgress& p) {
        if (each_turn) each_turn(p);
        if (std::chrono::steady_clock::now() > until) stop = true;
      });
}

TEST(Scheduler, BatchesOfEveryJobAreInTheQueueAtOnce) {
  Rig rig(HoldThenReverse(12));  // answers nothing until all three batches are out
  Scheduler scheduler(rig.worker, rig.config, 1);
  std::vector<FakeJob*> jobs;
  for (int id = 0; id < 3; ++id) jobs.push_back(AddJob(scheduler, id, 4, 1));
  ASSERT_EQ(RunBounded(scheduler), Scheduler::Outcome::kFinished);
  EXPECT_EQ(rig.worker.most_held(), 12u);
  for (auto* job : jobs) EXPECT_EQ(job->completed.size(), 1u);
}

TEST(Scheduler, ResultsReachTheirJobAndPositionWhateverTheOrderTheyArriveIn) {
  Rig rig(HoldThenInterleave(10));
  Scheduler scheduler(rig.worker, rig.config, 1);
  FakeJob* a = AddJob(scheduler, 1, 5, 3);
  FakeJob* b = AddJob(scheduler, 2, 5, 3);
  ASSERT_EQ(RunBounded(scheduler), Scheduler::Outcome::kFinished);
  for (auto [id, job] : {std::pair{1, a}, std::pair{2, b}}) {
    ASSERT_EQ(job->completed.size(), 3u) << "job " << id;
    for (std::uint64_t batch = 0; batch < 3; ++batch) {
      const auto& results = job->completed[batch];
      ASSERT_EQ(results.size(), 5u);
      for (std::size_t p = 0; p < 5; ++p) {
        EXPECT_EQ(results[p].x(), FakeJob::Tag(id, batch, p))
            << "job " << id << " batch " << batch << " position " << p;
        EXPECT_EQ(results[p].task_id(), 0u) << "a task id (different every run) left in a result";
      }
    }
  }
  EXPECT_EQ(scheduler.progress().batches_done, 6u);
  EXPECT_EQ(scheduler.progress().evaluations_done, 30u);
  EXPECT_EQ(scheduler.progress().jobs_finished, 2u);
}

TEST(Scheduler, AJobIsToldItsBatchOnlyWhenAllOfItIsIn) {
  std::atomic<bool> release{false};
  // Answers positions 0 and 2 at once; position 1 (tag 1) only once released.
  Rig rig([&](const Held& held) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < held.size(); ++i)
      if (TagOf(held[i]) != 1 || release) order.push_back(i);
    return order;
  });
  Scheduler scheduler(rig.worker, rig.config, 1);
  FakeJob* job = AddJob(scheduler, 0, 3, 1);
  bool seen_two_of_three = false;
  const auto outcome = RunBounded(scheduler, [&](const SchedulerProgress& p) {
    if (p.evaluations_done != 2 || release) return;
    seen_two_of_three = true;
    EXPECT_TRUE(job->completed.empty()) << "completed with one result missing";
    // What a checkpoint would keep: the two results already in, at their positions.
    const auto states = scheduler.Snapshot();
    ASSERT_EQ(states.size(), 1u);
    ASSERT_EQ(states[0].partial_size(), 2);
    EXPECT_EQ(states[0].partial(0).position(), 0u);
    EXPECT_EQ(states[0].partial(0).result().x(), FakeJob::Tag(0, 0, 0));
    EXPECT_EQ(states[0].partial(1).position(), 2u);
    EXPECT_EQ(states[0].partial(1).result().x(), FakeJob::Tag(0, 0, 2));
    release = true;
  });
  ASSERT_EQ(outcome, Scheduler::Outcome::kFinished);
  EXPECT_TRUE(seen_two_of_three);
  ASSERT_EQ(job->completed.size(), 1u);
  ASSERT_EQ(job->completed[0].size(), 3u);
  for (std::size_t p = 0; p < 3; ++p) EXPECT_EQ(job->completed[0][p].x(), FakeJob::Tag(0, 0, p));
}

// seeds[job][batch * size + position], as the worker saw them.
std::vector<std::vector<std::string>> SeedsOfARun(Policy policy, std::uint64_t experiment_seed) {
  Rig rig(std::move(policy));
  Scheduler scheduler(rig.worker, rig.config, experiment_seed);
  std::vector<FakeJob*> jobs = {AddJob(scheduler, 1, 4, 2), AddJob(scheduler, 2, 4, 2)};
  EXPECT_EQ(RunBounded(scheduler), Scheduler::Outcome::kFinished);
  std::vector<std::vector<std::string>> seeds;
  for (auto* job : jobs) {
    auto& s = seeds.emplace_back();
    for (const auto& batch : job->completed)
      for (const auto& r : batch) s.push_back(r.death_detail());
  }
  return seeds;
}

TEST(Scheduler, TaskSeedsDependOnWhatIsEvaluatedNotOnArrivalOrder) {
  const auto reversed = SeedsOfARun(HoldThenReverse(8), 99);
  const auto interleaved = SeedsOfARun(HoldThenInterleave(8), 99);
  const auto in_order = SeedsOfARun(AnswerAll(), 99);
  ASSERT_EQ(reversed.size(), 2u);
  ASSERT_EQ(reversed[0].size(), 8u);
  EXPECT_EQ(reversed, interleaved);
  EXPECT_EQ(reversed, in_order);
  std::set<std::string> distinct;
  for (const auto& job : reversed) distinct.insert(job.begin(), job.end());
  EXPECT_EQ(distinct.size(), 16u) << "two tasks (jobs, batches or positions) share a seed";
  EXPECT_NE(SeedsOfARun(AnswerAll(), 100), reversed) << "the experiment seed does not reach the task seeds";
}

TEST(Scheduler, ATaskFailingEveryAttemptIsRecordedDeadAsEvaluationFailed) {
  Rig rig(
      AnswerAll(), [](double tag) { return tag == 1; }, /*max_attempts=*/2);
  Scheduler scheduler(rig.worker, rig.config, 1);
  FakeJob* job = AddJob(scheduler, 0, 3, 1);
  ASSERT_EQ(RunBounded(scheduler), Scheduler::Outcome::kFinished);
  ASSERT_EQ(job->completed.size(), 1u);
  const auto& results = job->completed[0];
  ASSERT_EQ(results.size(), 3u);
  EXPECT_FALSE(results[0].dead());
  EXPECT_FALSE(results[2].dead());
  EXPECT_TRUE(results[1].dead());
  EXPECT_EQ(results[1].death_reason(), v1::DEATH_REASON_EVALUATION_FAILED);
  EXPECT_NE(results[1].death_detail().find("fake failure of tag"), std::string::npos) << results[1].death_detail();
  EXPECT_EQ(results[1].contact_rows(), static_cast<std::uint32_t>(sim::ControlSteps(rig.config.simulation())));
  EXPECT_EQ(rig.worker.received(), 4u);  // the failing task twice
  EXPECT_EQ(scheduler.progress().evaluations_failed, 1u);
  EXPECT_EQ(scheduler.progress().evaluations_done, 3u);
}

TEST(Scheduler, FollowUpsRunOnceTheirJobHasFinished) {
  Rig rig(AnswerAll());
  Scheduler scheduler(rig.worker, rig.config, 1);
  auto follow_up = std::make_unique<FakeJob>(2, 2, 2);
  FakeJob* second = follow_up.get();
  FakeJob* first = AddJob(scheduler, 1, 2, 1);
  first->follow_ups.push_back(std::move(follow_up));
  ASSERT_EQ(RunBounded(scheduler), Scheduler::Outcome::kFinished);
  EXPECT_EQ(scheduler.jobs().size(), 2u);
  EXPECT_EQ(first->completed.size(), 1u);
  ASSERT_EQ(second->completed.size(), 2u);
  EXPECT_EQ(second->completed[1][1].x(), FakeJob::Tag(2, 1, 1));
  EXPECT_EQ(scheduler.progress().jobs_finished, 2u);
}

TEST(Scheduler, ResultsRestoredFromACheckpointAreNotSentAgain) {
  Rig rig(AnswerAll());
  Scheduler scheduler(rig.worker, rig.config, 1);
  auto job = std::make_unique<FakeJob>(0, 3, 1);
  FakeJob* raw = job.get();
  v1::PartialResult restored;
  restored.set_position(1);
  restored.mutable_result()->set_x(42);
  scheduler.Add(std::move(job), {restored});
  ASSERT_EQ(RunBounded(scheduler), Scheduler::Outcome::kFinished);
  EXPECT_EQ(rig.worker.received(), 2u);
  ASSERT_EQ(raw->completed.size(), 1u);
  EXPECT_EQ(raw->completed[0][0].x(), FakeJob::Tag(0, 0, 0));
  EXPECT_EQ(raw->completed[0][1].x(), 42);
  EXPECT_EQ(raw->completed[0][2].x(), FakeJob::Tag(0, 0, 2));
}

// A Rig whose config asks for evaluation reuse.
struct ReusingRig : Rig {
  explicit ReusingRig(Policy policy) : Rig(std::move(policy)) { config.mutable_cluster()->set_reuse_evaluations(true); }
};

// Batches of `size` whose genomes repeat with period 3 (tags 100 b + i % 3), and which claims to
// know the result of tag 100 b (x = -5, which no worker would answer) for the batch b it is on.
class RepeatingJob : public FakeJob {
 public:
  RepeatingJob(std::size_t size, std::uint64_t batches) : FakeJob(0, size, batches), size_(size) {}
  std::vector<jobs::TaskSpec> Batch() override {
    std::vector<jobs::TaskSpec> batch(size_);
    for (std::size_t i = 0; i < size_; ++i) batch[i].genome.add_direct_genes(100.0 * batch_number() + i % 3);
    known_genome_.clear_direct_genes();
    known_genome_.add_direct_genes(100.0 * batch_number());
    known_result_.set_x(-5);
    return batch;
  }
  std::vector<jobs::KnownResult> KnownResults() const override { return {{&known_genome_, {}, false, &known_result_}}; }

 private:
  std::size_t size_;
  v1::Genome known_genome_;
  v1::EvaluationResult known_result_;
};

TEST(Scheduler, ReuseSendsEachDistinctUnknownTaskOnceAndGivesEveryPositionItsResult) {
  ReusingRig rig(AnswerAll());
  Scheduler scheduler(rig.worker, rig.config, 1);
  ASSERT_TRUE(scheduler.reusing());
  auto job = std::make_unique<RepeatingJob>(8, 3);
  RepeatingJob* raw = job.get();
  scheduler.Add(std::move(job));
  ASSERT_EQ(RunBounded(scheduler), Scheduler::Outcome::kFinished);
  EXPECT_EQ(rig.worker.received(), 2u * 3u) << "tags 100 b + 1 and + 2, once per batch";
  ASSERT_EQ(raw->completed.size(), 3u);
  for (std::uint64_t b = 0; b < 3; ++b)
    for (std::size_t i = 0; i < 8; ++i)
      EXPECT_EQ(raw->completed[b][i].x(), i % 3 == 0 ? -5.0 : 100.0 * b + i % 3) << "batch " << b << " position " << i;
  EXPECT_EQ(scheduler.progress().evaluations_done, 24u);
  EXPECT_EQ(scheduler.progress().evaluations_reused, 18u);
}

TEST(Scheduler, WithoutReuseEveryTaskIsEvaluated) {
  Rig rig(AnswerAll());
  Scheduler scheduler(rig.worker, rig.config, 1);  // cluster.reuse_evaluations unset: off
  EXPECT_FALSE(scheduler.reusing());
  auto job = std::make_unique<RepeatingJob>(8, 2);
  RepeatingJob* raw = job.get();
  scheduler.Add(std::move(job));
  ASSERT_EQ(RunBounded(scheduler), Scheduler::Outcome::kFinished);
  EXPECT_EQ(rig.worker.received(), 16u);
  EXPECT_EQ(raw->completed[1][3].x(), 100.0);
  EXPECT_EQ(scheduler.progress().evaluations_reused, 0u);
}

TEST(Scheduler, QuickStepNeverReuses) {
  ReusingRig rig(AnswerAll());
  rig.config.mutable_simulation()->set_stepper(v1::STEPPER_QUICK_STEP);
  Scheduler scheduler(rig.worker, rig.config, 1);
  EXPECT_FALSE(scheduler.reusing()) << "QuickStep's results depend on the task seed";
}

TEST(Scheduler, ACopyTakesItsSourceRestoredFromACheckpoint) {
  ReusingRig rig(AnswerAll());
  Scheduler scheduler(rig.worker, rig.config, 1);
  auto job = std::make_unique<RepeatingJob>(6, 1);
  RepeatingJob* raw = job.get();
  v1::PartialResult restored;
  restored.set_position(1);
  restored.mutable_result()->set_x(42);
  scheduler.Add(std::move(job), {restored});
  ASSERT_EQ(RunBounded(scheduler), Scheduler::Outcome::kFinished);
  EXPECT_EQ(rig.worker.received(), 1u) << "only tag 2";
  ASSERT_EQ(raw->completed.size(), 1u);
  EXPECT_EQ(raw->completed[0][1].x(), 42);
  EXPECT_EQ(raw->completed[0][4].x(), 42) << "position 4 repeats position 1";
  EXPECT_EQ(raw->completed[0][5].x(), 2);
  EXPECT_EQ(scheduler.progress().evaluations_reused, 4u) << "positions 0, 3 (known), 4 and 5 (copies)";
}

TEST(Scheduler, ASnapshotLeavesReusedResultsOutSoAResumeReusesTheSameWay) {
  std::vector<v1::PartialResult> saved;
  {
    ReusingRig rig([](const Held& held) {
      // Answers the task of tag 1 only; the one of tag 2 stays outstanding.
      std::vector<std::size_t> order;
      for (std::size_t i = 0; i < held.size(); ++i)
        if (TagOf(held[i]) == 1) order.push_back(i);
      return order;
    });
    Scheduler scheduler(rig.worker, rig.config, 1);
    scheduler.Add(std::make_unique<RepeatingJob>(6, 1));
    std::atomic<bool> stop{false};
    scheduler.Run(
        stop, [](const SchedulerProgress&) {}, [&](const SchedulerProgress& p) { stop = p.evaluations_done >= 1; });
    const auto states = scheduler.Snapshot();
    ASSERT_EQ(states.size(), 1u);
    saved.assign(states[0].partial().begin(), states[0].partial().end());
  }
  ASSERT_EQ(saved.size(), 1u) << "only the evaluated result of position 1; known and copied ones are planned again";
  EXPECT_EQ(saved[0].position(), 1u);
  ReusingRig rig(AnswerAll());
  Scheduler resumed(rig.worker, rig.config, 1);
  resumed.Add(std::make_unique<RepeatingJob>(6, 1), saved);
  ASSERT_EQ(RunBounded(resumed), Scheduler::Outcome::kFinished);
  EXPECT_EQ(resumed.progress().evaluations_reused, 4u) << "as in an uninterrupted run";
  EXPECT_EQ(rig.worker.received(), 1u);
}

// A job whose every task is known: its batches complete without any worker, one after another,
// and the scheduler neither recurses per batch nor waits for a result that is never sent.
class AllKnownJob : public FakeJob {
 public:
  explicit AllKnownJob(std::uint64_t batches) : FakeJob(0, 4, batches) { known_result_.set_x(7); }
  std::vector<jobs::TaskSpec> Batch() override {
    std::vector<jobs::TaskSpec> batch(4);
    for (auto& task : batch) task.genome.add_direct_genes(1.0);
    genome_ = batch[0].genome;
    return batch;
  }
  std::vector<jobs::KnownResult> KnownResults() const override { return {{&genome_, {}, false, &known_result_}}; }

 private:
  v1::Genome genome_;
  v1::EvaluationResult known_result_;
};

TEST(Scheduler, BatchesWhoseResultsAreAllKnownCompleteWithoutWorkers) {
  ReusingRig rig(AnswerAll());
  Scheduler scheduler(rig.worker, rig.config, 1);
  auto job = std::make_unique<AllKnownJob>(100000);
  AllKnownJob* raw = job.get();
  scheduler.Add(std::move(job));
  ASSERT_EQ(RunBounded(scheduler), Scheduler::Outcome::kFinished);
  EXPECT_EQ(raw->completed.size(), 100000u);
  EXPECT_EQ(raw->completed.back()[3].x(), 7);
  EXPECT_EQ(rig.worker.received(), 0u);
}

// What a run of `jobs` FakeJobs (`size` tasks, `batches` batches each; job 2 has a follow-up) gave
// every job, and what the worker received, in order, under an admission window.
struct WindowedRun {
  std::vector<std::string> results;  // every job's batches' results, serialized, in job order
  std::vector<double> received;
  std::size_t most_outstanding = 0;
  std::size_t most_held = 0;
};
const double kFailing = FakeJob::Tag(3, 1, 4);  // with `failing`, the one task that fails on every attempt
WindowedRun RunWindowed(AdmissionWindow window, Policy policy, bool failing) {
  Rig rig(std::move(policy), [failing](double tag) { return failing && tag == kFailing; });
  Scheduler scheduler(rig.worker, rig.config, 9, window);
  std::vector<FakeJob*> jobs;
  for (int id = 0; id < 5; ++id) jobs.push_back(AddJob(scheduler, id, 7, 3));
  jobs[2]->follow_ups.push_back(std::make_unique<FakeJob>(7, 5, 2));
  FakeJob* follow_up = static_cast<FakeJob*>(jobs[2]->follow_ups.back().get());
  jobs.push_back(follow_up);
  WindowedRun run;
  EXPECT_EQ(RunBounded(scheduler,
                       [&](const SchedulerProgress&) {
                         run.most_outstanding = std::max(run.most_outstanding, scheduler.outstanding());
                       }),
            Scheduler::Outcome::kFinished);
  for (auto* job : jobs) {
    std::string all;
    for (const auto& batch : job->completed)
      for (const auto& r : batch) all += r.SerializeAsString();
    run.results.push_back(all);
  }
  run.received = rig.worker.received_tags();
  run.most_outstanding = std::max(run.most_outstanding, scheduler.most_outstanding());
  run.most_held = rig.worker.most_held();
  EXPECT_EQ(scheduler.outstanding(), 0u);
  EXPECT_EQ(scheduler.waiting(), 0u);
  EXPECT_EQ(scheduler.batches_waiting(), 0u);
  EXPECT_EQ(scheduler.progress().jobs_finished, 6u);
  EXPECT_EQ(scheduler.progress().jobs_running, 0u);
  EXPECT_EQ(scheduler.progress().evaluations_done, 5u * 7 * 3 + 5 * 2);
  EXPECT_EQ(scheduler.progress().evaluations_failed, failing ? 1u : 0u);
  return run;
}

// Compares whole results, not printed when they differ (each holds a contact matrix).
void ExpectSameResults(const WindowedRun& a, const WindowedRun& b, const std::string& what) {
  ASSERT_EQ(a.results.size(), b.results.size()) << what;
  for (std::size_t j = 0; j < a.results.size(); ++j)
    EXPECT_TRUE(a.results[j] == b.results[j]) << what << ": job " << j << "'s results differ";
}

TEST(Scheduler, ATinyWindowGivesTheSameResultsInTheSameOrderAsABigOneAndNeverHasMoreOut) {
  const WindowedRun big = RunWindowed({}, AnswerAll(), false);
  ASSERT_EQ(big.most_outstanding, 35u);  // every first batch out at once: nothing held back
  ASSERT_EQ(big.received.size(), 5u * 7 * 3 + 5 * 2);
  EXPECT_EQ(big.received[0], FakeJob::Tag(0, 0, 0));
  EXPECT_EQ(big.received[7], FakeJob::Tag(1, 0, 0));
  const WindowedRun big_failing = RunWindowed({}, AnswerAll(), true);
  for (std::size_t window : {1, 3, 8}) {
    const std::string what = "window " + std::to_string(window);
    const WindowedRun tiny = RunWindowed({window, 0}, AnswerAll(), false);
    EXPECT_LE(tiny.most_outstanding, window) << what;
    EXPECT_LE(tiny.most_held, window) << what;
    EXPECT_EQ(tiny.most_outstanding, window) << what << ": the window is not used";
    ExpectSameResults(tiny, big, what);
    // The same tasks in the same order as with no window: FIFO over batches, then positions.
    EXPECT_EQ(tiny.received, big.received) << what;
    // A task failing every attempt (sent 3 times) is recorded the same way whatever the window.
    const WindowedRun failing = RunWindowed({window, 0}, AnswerAll(), true);
    EXPECT_LE(failing.most_outstanding, window) << what;
    ExpectSameResults(failing, big_failing, what + ", one task failing");
    EXPECT_EQ(std::count(failing.received.begin(), failing.received.end(), kFailing), 3) << what;
  }
}

TEST(Scheduler, ResultsUnderATinyWindowDoNotDependOnTheOrderTheyArriveIn) {
  const WindowedRun in_order = RunWindowed({4, 0}, AnswerAll(), true);
  const WindowedRun reversed = RunWindowed(
      {4, 0},
      [](const Held& held) {
        std::vector<std::size_t> order(held.size());  // newest first
        std::iota(order.rbegin(), order.rend(), 0);
        return order;
      },
      true);
  ExpectSameResults(reversed, in_order, "reversed");
  EXPECT_LE(reversed.most_held, 4u);
}

TEST(Scheduler, TheWindowGrowsWithTheWorkersSlotsSoNoSlotWaitsForWork) {
  EXPECT_EQ(AdmissionWindow{}.For(0), 10000u);
  EXPECT_EQ(AdmissionWindow{}.For(2500), 10000u);
  EXPECT_EQ(AdmissionWindow{}.For(5000), 20000u);
  // One worker of capacity 64 that answers only once it holds 64: a window below its capacity would
  // never finish; twice its capacity fills it and keeps 64 more queued at the evaluator.
  Rig rig(HoldThenReverse(64));
  Scheduler scheduler(rig.worker, rig.config, 1, {1, 2});
  FakeJob* job = AddJob(scheduler, 0, 192, 1);  // three times the worker's 64
  std::size_t most = 0;
  ASSERT_EQ(RunBounded(scheduler, [&](const SchedulerProgress&) { most = std::max(most, scheduler.outstanding()); }),
            Scheduler::Outcome::kFinished);
  EXPECT_EQ(rig.worker.worker_slots(), 64u);
  EXPECT_EQ(rig.worker.most_held(), 64u);
  EXPECT_EQ(scheduler.most_outstanding(), 128u);
  EXPECT_LE(most, 128u);
  ASSERT_EQ(job->completed.size(), 1u);
  for (std::size_t p = 0; p < 192; ++p) EXPECT_EQ(job->completed[0][p].x(), FakeJob::Tag(0, 0, p));
}

TEST(Scheduler, ASnapshotKeepsTheRestoredResultsOfABatchTheWindowHasNotStartedYet) {
  std::atomic<bool> release{false};
  Rig rig([&](const Held& held) {
    std::vector<std::size_t> order;
    if (release)
      for (std::size_t i = 0; i < held.size(); ++i) order.push_back(i);
    return order;
  });
  Scheduler scheduler(rig.worker, rig.config, 1, {2, 0});
  FakeJob* first = AddJob(scheduler, 0, 4, 1);
  auto job = std::make_unique<FakeJob>(1, 3, 1);
  FakeJob* second = job.get();
  v1::PartialResult restored;
  restored.set_position(1);
  restored.mutable_result()->set_x(42);
  scheduler.Add(std::move(job), {restored});
  bool seen = false;
  const auto outcome = RunBounded(scheduler, [&](const SchedulerProgress&) {
    if (release || rig.worker.received() < 2) return;
    // The first job's two tasks fill the window: the second job's batch is not made yet.
    EXPECT_EQ(scheduler.outstanding(), 2u);
    EXPECT_EQ(scheduler.batches_waiting(), 1u);
    const auto states = scheduler.Snapshot();
    ASSERT_EQ(states.size(), 2u);
    EXPECT_EQ(states[0].partial_size(), 0);
    ASSERT_EQ(states[1].partial_size(), 1);
    EXPECT_EQ(states[1].partial(0).position(), 1u);
    EXPECT_EQ(states[1].partial(0).result().x(), 42);
    seen = true;
    release = true;
  });
  ASSERT_EQ(outcome, Scheduler::Outcome::kFinished);
  EXPECT_TRUE(seen);
  EXPECT_EQ(rig.worker.received(), 6u);  // 4 + the 2 not restored
  ASSERT_EQ(second->completed.size(), 1u);
  EXPECT_EQ(second->completed[0][1].x(), 42);
  EXPECT_EQ(second->completed[0][2].x(), FakeJob::Tag(1, 0, 2));
  ASSERT_EQ(first->completed.size(), 1u);
}

}  // namespace
}  // namespace evosig::scheduling
