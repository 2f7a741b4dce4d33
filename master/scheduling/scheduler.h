// Runs many jobs at once over a TaskEvaluator (in the master, the broker): every job's current
// batch is queued together, so workers never idle at one run's generation barrier. Results are
// stored by (job, position) and a job is told its batch only when all of it is in, so arrival order
// never matters.
//
// Admission is bounded: at most a window of tasks is at the broker (queued or in flight); the rest
// wait as the job's TaskSpecs, in submission order (FIFO over jobs, then positions), and become an
// EvaluationTask (a copy of the simulation settings, ~2 KB with the broker's bookkeeping) only when
// they go out. Without it the 100 signature jobs that start together at the paper's width put
// 300,000 tasks at the broker at once (docs/deployment.md, "Rehearsing the paper's run").
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "master/accounting/evaluation_tally.h"
#include "master/cluster/task_evaluator.h"
#include "master/jobs/job.h"
#include "proto/experiment.pb.h"

namespace evosig::scheduling {

struct SchedulerProgress {
  std::uint64_t batches_done = 0;  // completed batches (generations) of all jobs, this incarnation
  std::uint64_t evaluations_done = 0;
  std::uint64_t evaluations_failed = 0;  // tasks given up on after max_attempts
  // Of evaluations_done, those whose result was known and reused, not evaluated (evaluation_reuse.h).
  std::uint64_t evaluations_reused = 0;
  accounting::EvaluationTallies tallies;  // over the whole experiment (restored from the checkpoint)
  std::size_t jobs_running = 0;
  std::size_t jobs_finished = 0;
};

// A task given up on: which job it belonged to and why it failed.
struct FailureRecord {
  std::string job;
  std::string reason;
};

// How many tasks may be at the broker at once: the larger of `minimum` and `per_worker_slot` times
// the connected workers' summed capacity. The defaults: 10,000 is one generation of the paper's
// whole evolution stage (100 runs x 100 individuals), so evolution is never held back, and is
// ~20 MB of tasks; 4 per slot leaves every slot three tasks queued behind the one it runs, so on a
// cluster too large for the minimum the broker never runs dry between two scheduler turns (a turn
// takes at most one Poll, 100 ms, and ends early whenever something completes).
struct AdmissionWindow {
  std::size_t minimum = 10000;
  std::size_t per_worker_slot = 4;
  // Never below one, so the scheduler always makes progress.
  std::size_t For(std::size_t worker_slots) const {
    return std::max<std::size_t>({1, minimum, per_worker_slot * worker_slots});
  }
};

class Scheduler {
 public:
  enum class Outcome { kFinished, kStopped };

  Scheduler(cluster::TaskEvaluator& evaluator, const v1::ExperimentConfig& config, std::uint64_t seed,
            AdmissionWindow window = {});

  // Whether known results are reused: cluster.reuse_evaluations and an exact stepper.
  bool reusing() const { return reuse_; }

  // `partial`: results of the job's current batch already in (from a checkpoint); not sent again.
  void Add(std::unique_ptr<jobs::Job> job, std::vector<v1::PartialResult> partial = {});
  // Until every job (and follow-up) has finished, or `stop` becomes true (then in-flight
  // evaluations are abandoned; Snapshot keeps the results already in). `tick` is called about
  // once a second, `between_batches` after every loop turn, when no job is inside Complete.
  Outcome Run(const std::atomic<bool>& stop, const std::function<void(const SchedulerProgress&)>& tick,
              const std::function<void(const SchedulerProgress&)>& between_batches = {});

  // Every job's state with the results of its current batch that are already in.
  std::vector<v1::JobState> Snapshot();
  void set_progress(const SchedulerProgress& progress) { progress_ = progress; }

  const std::vector<std::unique_ptr<jobs::Job>>& jobs() const { return jobs_; }
  // Tasks at the broker now (queued or in flight), and the most there were at once.
  std::size_t outstanding() const { return owners_.size(); }
  std::size_t most_outstanding() const { return most_outstanding_; }
  // Tasks of started batches not yet submitted, and batches not yet started (held back by the window).
  std::size_t waiting() const { return waiting_.size(); }
  std::size_t batches_waiting() const { return starts_.size(); }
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
    std::vector<jobs::TaskSpec> specs;  // the batch; a position's spec is moved out when it is submitted
  };
  struct PendingStart {
    std::size_t job;
    std::vector<v1::PartialResult> partial;
  };
  // Queues the job's batch to start (after every batch queued before it) and admits what fits.
  void Launch(std::size_t job_index, std::vector<v1::PartialResult> partial = {});
  // Makes the job's batch and queues its tasks; true when the batch has every result already.
  bool StartBatch(std::size_t job_index, std::vector<v1::PartialResult> partial);
  // Fills the window: waiting tasks first, oldest first, then the next batches to start (and the
  // batches and follow-ups of those that complete without a worker), without recursion.
  void Admit();
  // Makes the position's EvaluationTask and hands it to the broker.
  void Submit(std::size_t job_index, std::size_t position);
  bool Pending(std::size_t job_index) const;
  // Tells the job its batch; returns the jobs whose next batch is to start (itself or follow-ups).
  std::vector<std::size_t> FinishBatch(std::size_t job_index);
  void Accept(cluster::CompletedTask& completed);  // takes the result

  cluster::TaskEvaluator& evaluator_;
  const v1::ExperimentConfig& config_;
  std::uint64_t seed_;
  bool reuse_;
  std::uint64_t id_prefix_;
  std::uint64_t next_id_ = 0;
  std::vector<std::unique_ptr<jobs::Job>> jobs_;
  std::unordered_map<std::size_t, Running> running_;  // by job index
  std::unordered_map<std::size_t, std::vector<v1::PartialResult>> restored_partial_;
  std::unordered_map<std::uint64_t, std::pair<std::size_t, std::size_t>> owners_;  // task id -> (job, position)
  AdmissionWindow admission_;
  std::size_t window_;  // admission_ for the workers connected at the last loop turn
  std::size_t most_outstanding_ = 0;
  std::deque<std::pair<std::size_t, std::size_t>> waiting_;  // (job, position) not yet submitted, FIFO
  std::deque<PendingStart> starts_;                          // batches not yet made, FIFO
  SchedulerProgress progress_;
  std::deque<FailureRecord> recent_failures_;
};

// The result recorded for a task that failed on every attempt: dead, with the reason.
v1::EvaluationResult FailedEvaluation(const v1::EvaluationTask& task, const std::string& why);

}  // namespace evosig::scheduling
