// Runs many jobs at once over the broker: every job's current batch is in the queue together, so
// workers never idle at one run's generation barrier. Results are stored by (job, position) and a
// job is told its batch only when all of it is in, so arrival order never matters.
#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "master/cluster/broker.h"
#include "master/jobs/job.h"
#include "master/run/evaluation_tally.h"
#include "proto/experiment.pb.h"

namespace evosig {

struct SchedulerProgress {
  std::uint64_t batches_done = 0;  // completed batches (generations) of all jobs, this incarnation
  std::uint64_t evaluations_done = 0;
  std::uint64_t evaluations_failed = 0;  // tasks given up on after max_attempts
  // Of evaluations_done, those whose result was known and reused, not evaluated (evaluation_reuse.h).
  std::uint64_t evaluations_reused = 0;
  EvaluationTallies tallies;  // over the whole experiment (restored from the checkpoint)
  std::size_t jobs_running = 0;
  std::size_t jobs_finished = 0;
};

// A task given up on: which job it belonged to and why it failed.
struct FailureRecord {
  std::string job;
  std::string reason;
};

class Scheduler {
 public:
  enum class Outcome { kFinished, kStopped };

  Scheduler(Broker& broker, const v1::ExperimentConfig& config, std::uint64_t seed);

  // Whether known results are reused: cluster.reuse_evaluations and an exact stepper.
  bool reusing() const { return reuse_; }

  // `partial`: results of the job's current batch already in (from a checkpoint); not sent again.
  void Add(std::unique_ptr<Job> job, std::vector<v1::PartialResult> partial = {});
  // Until every job (and follow-up) has finished, or `stop` becomes true (then in-flight
  // evaluations are abandoned; Snapshot keeps the results already in). `tick` is called about
  // once a second, `between_batches` after every loop turn, when no job is inside Complete.
  Outcome Run(const std::atomic<bool>& stop, const std::function<void(const SchedulerProgress&)>& tick,
              const std::function<void(const SchedulerProgress&)>& between_batches = {});

  // Every job's state with the results of its current batch that are already in.
  std::vector<v1::JobState> Snapshot();
  void set_progress(const SchedulerProgress& progress) { progress_ = progress; }

  const std::vector<std::unique_ptr<Job>>& jobs() const { return jobs_; }
  const SchedulerProgress& progress() const { return progress_; }
  // The newest failures of this session, oldest first (at most kRecentFailures).
  static constexpr std::size_t kRecentFailures = 10;
  const std::deque<FailureRecord>& recent_failures() const { return recent_failures_; }

 private:
  struct Running {
    std::vector<std::optional<v1::EvaluationResult>> results;
    std::vector<std::optional<std::size_t>> copy_of;  // positions that take another's result
    std::vector<bool> reused_at;                      // positions filled without an evaluation
    std::size_t missing = 0;                          // results still expected from workers
    std::uint64_t reused = 0;
  };
  // Starts the job's batch and every batch that completes without a worker (all results known),
  // and the follow-ups of jobs that finish so, without recursion.
  void Launch(std::size_t job_index, std::vector<v1::PartialResult> partial = {});
  // True when the batch has every result already.
  bool StartBatch(std::size_t job_index, std::vector<v1::PartialResult> partial);
  // Tells the job its batch; returns the jobs whose next batch is to start (itself or follow-ups).
  std::vector<std::size_t> FinishBatch(std::size_t job_index);
  void Accept(CompletedTask& completed);  // takes the result

  Broker& broker_;
  const v1::ExperimentConfig& config_;
  std::uint64_t seed_;
  bool reuse_;
  std::uint64_t id_prefix_;
  std::uint64_t next_id_ = 0;
  std::vector<std::unique_ptr<Job>> jobs_;
  std::unordered_map<std::size_t, Running> running_;  // by job index
  std::unordered_map<std::size_t, std::vector<v1::PartialResult>> restored_partial_;
  std::unordered_map<std::uint64_t, std::pair<std::size_t, std::size_t>> owners_;  // task id -> (job, position)
  SchedulerProgress progress_;
  std::deque<FailureRecord> recent_failures_;
};

// The result recorded for a task that failed on every attempt: dead, with the reason.
v1::EvaluationResult FailedEvaluation(const v1::EvaluationTask& task, const std::string& why);

}  // namespace evosig
