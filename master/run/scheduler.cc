#include "master/run/scheduler.h"

#include <spdlog/spdlog.h>

#include <random>

#include "common/random/rng.h"
#include "common/sim/settings.h"
#include "common/util/contact_bits.h"
#include "common/util/fnv1a.h"
#include "master/jobs/task_of.h"

namespace evosig {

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

void Scheduler::Add(std::unique_ptr<Job> job, std::vector<v1::PartialResult> partial) {
  jobs_.push_back(std::move(job));
  if (!partial.empty()) restored_partial_[jobs_.size() - 1] = std::move(partial);
}

void Scheduler::StartBatch(std::size_t index, std::vector<v1::PartialResult> partial) {
  Job& job = *jobs_[index];
  std::vector<TaskSpec> batch = job.Batch();
  Running& running = running_[index];
  running.results.assign(batch.size(), std::nullopt);
  running.missing = batch.size();
  for (auto& p : partial) {
    if (p.position() >= batch.size() || running.results[p.position()]) continue;
    running.results[p.position()] = std::move(*p.mutable_result());
    --running.missing;
  }
  ++progress_.jobs_running;
  if (running.missing == 0) return FinishBatch(index);
  const std::string key = job.key();
  for (std::size_t i = 0; i < batch.size(); ++i) {
    if (running.results[i]) continue;
    v1::EvaluationTask task =
        TaskOf(std::move(batch[i]), config_.simulation(), TaskSeed(seed_, key, job.batch_number(), i));
    const std::uint64_t id = id_prefix_ | (next_id_++ & 0xffffffffffffULL);
    task.set_task_id(id);
    owners_[id] = {index, i};
    broker_.Submit(std::move(task));
  }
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
    recent_failures_.push_back({jobs_[index]->key(), completed.failure});
    if (recent_failures_.size() > kRecentFailures) recent_failures_.pop_front();
  }
  ++progress_.evaluations_done;
  if (--running.missing > 0) return;
  FinishBatch(index);
}

void Scheduler::FinishBatch(std::size_t index) {
  Running& running = running_[index];
  std::vector<v1::EvaluationResult> results;
  results.reserve(running.results.size());
  for (auto& r : running.results) results.push_back(std::move(*r));
  running_.erase(index);
  --progress_.jobs_running;
  ++progress_.batches_done;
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
                                  const std::function<void(const SchedulerProgress&)>& tick,
                                  const std::function<void(const SchedulerProgress&)>& between_batches) {
  const std::size_t initial = jobs_.size();  // StartBatch may add follow-ups
  for (std::size_t i = 0; i < initial; ++i) {
    if (jobs_[i]->Finished() || running_.count(i)) continue;
    auto partial = std::move(restored_partial_[i]);
    restored_partial_.erase(i);
    StartBatch(i, std::move(partial));
  }
  auto last_tick = std::chrono::steady_clock::now();
  while (!running_.empty()) {
    if (stop) return Outcome::kStopped;
    for (const auto& completed : broker_.Poll(std::chrono::milliseconds(100))) Accept(completed);
    if (between_batches) between_batches(progress_);
    const auto now = std::chrono::steady_clock::now();
    if (now - last_tick >= std::chrono::seconds(1)) {
      tick(progress_);
      last_tick = now;
    }
  }
  tick(progress_);
  return Outcome::kFinished;
}

std::vector<v1::JobState> Scheduler::Snapshot() {
  std::vector<v1::JobState> states(jobs_.size());
  for (std::size_t i = 0; i < jobs_.size(); ++i) {
    jobs_[i]->Save(states[i]);
    auto running = running_.find(i);
    if (running == running_.end()) continue;
    for (std::size_t p = 0; p < running->second.results.size(); ++p) {
      if (!running->second.results[p]) continue;
      auto* partial = states[i].add_partial();
      partial->set_position(static_cast<std::uint32_t>(p));
      *partial->mutable_result() = *running->second.results[p];
    }
  }
  return states;
}

}  // namespace evosig
