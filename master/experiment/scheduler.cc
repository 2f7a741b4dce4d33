#include "experiment/scheduler.h"

#include <random>

#include <spdlog/spdlog.h>

#include "random/rng.h"
#include "sim/settings.h"
#include "util/contact_bits.h"

namespace evosig {

namespace {
std::uint64_t KeyHash(const std::string& key) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : key) h = (h ^ ch) * 1099511628211ULL;
  return h;
}
}  // namespace

v1::EvaluationResult FailedEvaluation(const v1::EvaluationTask& task, const std::string& why) {
  v1::EvaluationResult r;
  r.set_task_id(task.task_id());
  r.set_dead(true);
  r.set_death_reason(v1::DEATH_REASON_EVALUATION_FAILED);
  r.set_death_detail(why);
  const auto rows = static_cast<std::uint32_t>(ControlSteps(task.settings()));
  r.set_contact_rows(rows);
  r.set_contact_legs(6);
  r.set_contacts(std::string(PackedBytes(static_cast<std::size_t>(rows) * 6), '\0'));
  return r;
}

Scheduler::Scheduler(Broker& broker, const v1::ExperimentConfig& config, std::uint64_t seed)
    : broker_(broker), config_(config), seed_(seed) {
  // Task ids only need to be unique among what any worker may still answer, across restarts of
  // the master too, so each incarnation gets its own random prefix. They never reach a result.
  std::random_device entropy;
  id_prefix_ = (static_cast<std::uint64_t>(entropy()) & 0xffffULL) << 48;
}

void Scheduler::Add(std::unique_ptr<Job> job) { jobs_.push_back(std::move(job)); }

void Scheduler::StartBatch(std::size_t index) {
  Job& job = *jobs_[index];
  std::vector<TaskSpec> batch = job.Batch();
  Running& running = running_[index];
  running.results.assign(batch.size(), std::nullopt);
  running.missing = batch.size();
  const std::uint64_t job_hash = KeyHash(job.key());
  for (std::size_t i = 0; i < batch.size(); ++i) {
    v1::EvaluationTask task;
    const std::uint64_t id = id_prefix_ | (next_id_++ & 0xffffffffffffULL);
    task.set_task_id(id);
    *task.mutable_genome() = std::move(batch[i].genome);
    for (auto leg : batch[i].removed_legs) task.add_removed_legs(leg);
    *task.mutable_settings() = config_.simulation();
    // The ODE seed depends on what is evaluated, never on when or where.
    task.set_seed(DeriveSeed(seed_, job_hash, job.batch_number(), i));
    owners_[id] = {index, i};
    broker_.Submit(std::move(task));
  }
  ++progress_.jobs_running;
}

void Scheduler::Accept(const CompletedTask& completed) {
  auto owner = owners_.find(completed.task_id);
  if (owner == owners_.end()) return;
  const auto [index, position] = owner->second;
  owners_.erase(owner);
  Running& running = running_[index];
  if (running.results[position]) return;
  if (completed.ok) {
    running.results[position] = completed.result;
    running.results[position]->clear_task_id();  // ids differ between runs; results must not
  } else {
    v1::EvaluationTask shape;
    *shape.mutable_settings() = config_.simulation();
    shape.set_task_id(completed.task_id);
    running.results[position] = FailedEvaluation(shape, completed.failure);
    ++progress_.evaluations_failed;
  }
  ++progress_.evaluations_done;
  if (--running.missing > 0) return;

  std::vector<v1::EvaluationResult> results;
  results.reserve(running.results.size());
  for (auto& r : running.results) results.push_back(std::move(*r));
  running_.erase(index);
  --progress_.jobs_running;
  Job& job = *jobs_[index];
  job.Complete(std::move(results));
  if (!job.Finished()) {
    StartBatch(index);
    return;
  }
  ++progress_.jobs_finished;
  for (auto& follow_up : job.FollowUps()) {
    jobs_.push_back(std::move(follow_up));
    if (!jobs_.back()->Finished()) StartBatch(jobs_.size() - 1);
  }
}

Scheduler::Outcome Scheduler::Run(const std::atomic<bool>& stop,
                                  const std::function<void(const SchedulerProgress&)>& tick) {
  for (std::size_t i = 0; i < jobs_.size(); ++i)
    if (!jobs_[i]->Finished() && !running_.count(i)) StartBatch(i);
  auto last_tick = std::chrono::steady_clock::now();
  while (!running_.empty()) {
    if (stop) return Outcome::kStopped;
    for (const auto& completed : broker_.Poll(std::chrono::milliseconds(100))) Accept(completed);
    const auto now = std::chrono::steady_clock::now();
    if (now - last_tick >= std::chrono::seconds(1)) {
      tick(progress_);
      last_tick = now;
    }
  }
  tick(progress_);
  return Outcome::kFinished;
}

}  // namespace evosig
