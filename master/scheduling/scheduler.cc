#include "master/scheduling/scheduler.h"

#include <spdlog/spdlog.h>

#include <random>

#include "common/random/rng.h"
#include "common/sim/settings.h"
#include "common/util/contact_bits.h"
#include "master/jobs/evaluation_task.h"
#include "master/scheduling/evaluation_reuse.h"

namespace evosig::scheduling {

v1::EvaluationResult FailedEvaluation(const v1::EvaluationTask& task, const std::string& why) {
  v1::EvaluationResult r;
  r.set_task_id(task.task_id());
  r.set_dead(true);
  r.set_death_reason(v1::DEATH_REASON_EVALUATION_FAILED);
  r.set_death_detail(why);
  const auto rows = static_cast<std::uint32_t>(sim::ControlSteps(task.settings()));
  r.set_contact_rows(rows);
  r.set_contact_legs(6);
  r.set_contacts(std::string(util::PackedBytes(static_cast<std::size_t>(rows) * 6), '\0'));
  return r;
}

Scheduler::Scheduler(cluster::TaskEvaluator& evaluator, const v1::ExperimentConfig& config, std::uint64_t seed,
                     AdmissionWindow window)
    : evaluator_(evaluator),
      config_(config),
      seed_(seed),
      reuse_(config.cluster().reuse_evaluations() && ReuseIsExact(config.simulation())),
      admission_(window),
      window_(window.For(evaluator.worker_slots())) {
  // Task ids only need to be unique among what any worker may still answer, across restarts of
  // the master too, so each incarnation gets its own random prefix. They never reach a result.
  std::random_device entropy;
  id_prefix_ = (static_cast<std::uint64_t>(entropy()) & 0xffffULL) << 48;
}

void Scheduler::Add(std::unique_ptr<jobs::Job> job, std::vector<v1::PartialResult> partial) {
  jobs_.push_back(std::move(job));
  if (!partial.empty()) restored_partial_[jobs_.size() - 1] = std::move(partial);
}

void Scheduler::Launch(std::size_t index, std::vector<v1::PartialResult> partial) {
  starts_.push_back({index, std::move(partial)});
  ++progress_.jobs_running;
  Admit();
}

void Scheduler::Admit() {
  while (owners_.size() < window_) {
    if (!waiting_.empty()) {
      Submit(waiting_.front().first, waiting_.front().second);
      waiting_.pop_front();
      continue;
    }
    if (starts_.empty()) break;
    // The next batch is made only now, when the window has room for it: a job's TaskSpecs (and
    // the mutants a signature job makes for them) exist only while its batch is about to go out.
    PendingStart start = std::move(starts_.front());
    starts_.pop_front();
    if (!StartBatch(start.job, std::move(start.partial))) continue;
    // Every result known without a worker: told at once; its next batch or follow-ups start
    // next, before batches queued later (as they did when every batch started at once).
    const std::vector<std::size_t> next = FinishBatch(start.job);
    for (auto it = next.rbegin(); it != next.rend(); ++it) starts_.push_front({*it, {}});
    progress_.jobs_running += next.size();
  }
  most_outstanding_ = std::max(most_outstanding_, owners_.size());
}

void Scheduler::Submit(std::size_t index, std::size_t position) {
  jobs::Job& job = *jobs_[index];
  Running& running = running_.at(index);
  v1::EvaluationTask task = jobs::MakeEvaluationTask(std::move(running.specs[position]), config_.simulation(),
                                                     jobs::TaskSeed(seed_, job.key(), job.batch_number(), position));
  const std::uint64_t id = id_prefix_ | (next_id_++ & 0xffffffffffffULL);
  task.set_task_id(id);
  owners_[id] = {index, position};
  evaluator_.Submit(std::move(task));
}

bool Scheduler::StartBatch(std::size_t index, std::vector<v1::PartialResult> partial) {
  jobs::Job& job = *jobs_[index];
  std::vector<jobs::TaskSpec> batch = job.Batch();
  Running& running = running_[index];
  running.results.assign(batch.size(), std::nullopt);
  running.copy_of.assign(batch.size(), std::nullopt);
  running.reused_at.assign(batch.size(), false);
  running.missing = batch.size();
  for (auto& p : partial) {
    if (p.position() >= batch.size() || running.results[p.position()]) continue;
    running.results[p.position()] = std::move(*p.mutable_result());
    --running.missing;
  }
  const std::string key = job.key();
  if (reuse_ && running.missing > 0) {
    std::vector<bool> have(batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) have[i] = running.results[i].has_value();
    ReusePlan plan = PlanReuse(batch, job.KnownResults(), have);
    if (plan.collisions > 0)
      spdlog::warn("{}: {} evaluation-identity hash collisions (evaluated)", key, plan.collisions);
    for (std::size_t i = 0; i < batch.size(); ++i) {
      running.reused_at[i] = plan.known[i].has_value() || plan.copy_of[i].has_value();
      if (plan.known[i]) {
        running.results[i] = std::move(plan.known[i]);
        running.results[i]->clear_task_id();
        // The seed this task would have been evaluated with: with reuse off the result says the same.
        running.results[i]->set_seed(jobs::TaskSeed(seed_, key, job.batch_number(), i));
      }
      running.copy_of[i] = plan.copy_of[i];
    }
    running.missing -= plan.reused;
    running.reused = plan.reused;
  }
  if (running.missing == 0) return true;
  // Queued behind every task already waiting, in position order: the order the broker would have
  // received them in without a window.
  for (std::size_t i = 0; i < batch.size(); ++i)
    if (!running.results[i] && !running.copy_of[i]) waiting_.emplace_back(index, i);
  running.specs = std::move(batch);
  return false;
}

void Scheduler::Accept(cluster::CompletedTask& completed) {
  auto owner = owners_.find(completed.task_id);
  if (owner == owners_.end()) return;
  const auto [index, position] = owner->second;
  owners_.erase(owner);
  Running& running = running_[index];
  if (running.results[position]) return;
  if (completed.ok) {
    running.results[position] = std::move(completed.result);
    running.results[position]->clear_task_id();  // ids differ between runs; results must not
  } else {
    v1::EvaluationTask shape;
    *shape.mutable_settings() = config_.simulation();
    shape.set_task_id(completed.task_id);
    running.results[position] = FailedEvaluation(shape, completed.failure);
    running.results[position]->clear_task_id();  // as for a result: the id is this incarnation's
    ++progress_.evaluations_failed;
    recent_failures_.push_back({jobs_[index]->key(), completed.failure});
    if (recent_failures_.size() > kRecentFailures) recent_failures_.pop_front();
  }
  ++progress_.evaluations_done;
  if (--running.missing > 0) return;
  for (std::size_t next : FinishBatch(index)) Launch(next);
}

std::vector<std::size_t> Scheduler::FinishBatch(std::size_t index) {
  Running& running = running_[index];
  jobs::Job& job = *jobs_[index];
  // A copy's source is never a copy itself, so one pass fills them all.
  const std::string key = job.key();
  for (std::size_t i = 0; i < running.copy_of.size(); ++i) {
    if (!running.copy_of[i]) continue;
    running.results[i] = running.results[*running.copy_of[i]];
    running.results[i]->set_seed(jobs::TaskSeed(seed_, key, job.batch_number(), i));  // its own, as evaluated
  }
  accounting::EvaluationTally& tally = progress_.tallies[{job.stage(), job.encoding()}];
  tally.tasks += running.results.size();
  tally.reused += running.reused;
  std::vector<v1::EvaluationResult> results;
  results.reserve(running.results.size());
  for (std::size_t i = 0; i < running.results.size(); ++i) {
    auto& r = *running.results[i];
    if (!running.reused_at[i] && r.death_reason() != v1::DEATH_REASON_EVALUATION_FAILED) {
      tally.physics_steps += r.physics_steps();
      tally.rows_planned += r.contact_rows();
      tally.rows_simulated += r.contact_rows_recorded();
    }
    results.push_back(std::move(r));
  }
  // Counted when the batch is told, so a batch cut by a checkpoint is counted once, on resume.
  progress_.evaluations_done += running.reused;
  progress_.evaluations_reused += running.reused;
  running_.erase(index);
  --progress_.jobs_running;
  ++progress_.batches_done;
  job.Complete(std::move(results));
  if (!job.Finished()) return {index};
  ++progress_.jobs_finished;
  std::vector<std::size_t> next;
  for (auto& follow_up : job.FollowUps()) {
    jobs_.push_back(std::move(follow_up));
    if (!jobs_.back()->Finished()) next.push_back(jobs_.size() - 1);
  }
  return next;
}

Scheduler::Outcome Scheduler::Run(const std::atomic<bool>& stop,
                                  const std::function<void(const SchedulerProgress&)>& tick,
                                  const std::function<void(const SchedulerProgress&)>& between_batches) {
  window_ = admission_.For(evaluator_.worker_slots());
  const std::size_t initial = jobs_.size();  // StartBatch may add follow-ups
  for (std::size_t i = 0; i < initial; ++i) {
    if (jobs_[i]->Finished() || running_.count(i) || Pending(i)) continue;
    auto partial = std::move(restored_partial_[i]);
    restored_partial_.erase(i);
    Launch(i, std::move(partial));
  }
  auto last_tick = std::chrono::steady_clock::now();
  while (!running_.empty() || !starts_.empty()) {
    if (stop) return Outcome::kStopped;
    for (auto& completed : evaluator_.Poll(std::chrono::milliseconds(100))) Accept(completed);
    window_ = admission_.For(evaluator_.worker_slots());  // workers come and go
    Admit();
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

bool Scheduler::Pending(std::size_t index) const {
  for (const auto& start : starts_)
    if (start.job == index) return true;
  return false;
}

std::vector<v1::JobState> Scheduler::Snapshot() {
  std::vector<v1::JobState> states(jobs_.size());
  for (std::size_t i = 0; i < jobs_.size(); ++i) {
    jobs_[i]->Save(states[i]);
    auto running = running_.find(i);
    if (running == running_.end()) continue;
    for (std::size_t p = 0; p < running->second.results.size(); ++p) {
      // Reused results are planned again on resume (and counted then), so they are not saved.
      if (!running->second.results[p] || running->second.reused_at[p]) continue;
      auto* partial = states[i].add_partial();
      partial->set_position(static_cast<std::uint32_t>(p));
      *partial->mutable_result() = *running->second.results[p];
    }
  }
  for (const auto& start : starts_)  // restored from a checkpoint, the batch not made again yet
    for (const auto& p : start.partial) *states[start.job].add_partial() = p;
  return states;
}

}  // namespace evosig::scheduling
