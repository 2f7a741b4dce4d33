#include "master/run/progress.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <fstream>
#include <map>

#include "common/genome/encoding.h"
#include "common/util/host_name.h"
#include "common/util/proto_io.h"
#include "master/accounting/planned_tasks.h"

namespace evosig::run {
namespace {

double Unix(std::chrono::system_clock::time_point t) {
  return std::chrono::duration<double>(t.time_since_epoch()).count();
}

std::uint32_t PlannedRuns(const v1::ExperimentConfig& c, jobs::Stage stage) {
  switch (stage) {
    case jobs::Stage::kEvolution:
    case jobs::Stage::kGait:
      return c.replicates();
    case jobs::Stage::kSignature:
      return c.signature().enabled() ? c.replicates() : 0;
    case jobs::Stage::kRecovery:
      return c.recovery().enabled() ? c.replicates() * c.recovery().scenarios_size() : 0;
  }
  return 0;
}

}  // namespace

std::string FormatDuration(double seconds) {
  if (!(seconds >= 0) || seconds > 1e9) return "?";
  const auto s = static_cast<long long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}h{:02d}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02d}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

ProgressReporter::ProgressReporter(const std::filesystem::path& run_dir, const v1::ExperimentConfig& config,
                                   const cluster::Broker& broker, const scheduling::Scheduler& scheduler,
                                   const Checkpointer& checkpointer, std::shared_ptr<ConsoleSink> console)
    : run_dir_(run_dir),
      config_(config),
      broker_(broker),
      scheduler_(scheduler),
      checkpointer_(checkpointer),
      console_(std::move(console)),
      done_at_start_(scheduler.progress().evaluations_done),
      started_(std::chrono::steady_clock::now()),
      started_wall_(std::chrono::system_clock::now()) {}

ProgressReporter::~ProgressReporter() {
  if (console_) console_->ShowProgress("");
}

v1::RunStatus ProgressReporter::Status(v1::RunState state) {
  const auto now = std::chrono::steady_clock::now();
  const auto wall = std::chrono::system_clock::now();
  samples_.push_back({now, scheduler_.progress().evaluations_done});
  while (samples_.size() > 2 && now - samples_.front().first > std::chrono::seconds(60)) samples_.pop_front();

  v1::RunStatus s;
  s.set_format_version(1);
  s.set_state(state);
  s.set_experiment(config_.name());
  s.set_surrogate(config_.surrogate());
  s.set_run_dir(std::filesystem::absolute(run_dir_).string());
  s.set_host(util::HostName());
  s.set_pid(getpid());
  s.set_started_unix(Unix(started_wall_));
  s.set_updated_unix(Unix(wall));
  s.set_update_interval_seconds(kStatusIntervalSeconds);
  AddEvaluations(state, now, s);
  AddStages(s);
  AddCluster(s);
  for (const auto& f : scheduler_.recent_failures()) {
    auto* fs = s.add_recent_failures();
    fs->set_job(f.job);
    fs->set_reason(f.reason);
  }
  if (!checkpointer_.none_written()) {
    auto* c = s.mutable_last_checkpoint();
    c->set_sequence(checkpointer_.last_sequence());
    c->set_written_unix(Unix(checkpointer_.last_written()));
    c->set_age_seconds(std::chrono::duration<double>(wall - checkpointer_.last_written()).count());
  }
  return s;
}

// Counts, the rates over the last minute and the session, and the ETA from the recent rate.
void ProgressReporter::AddEvaluations(v1::RunState state, std::chrono::steady_clock::time_point now,
                                      v1::RunStatus& s) const {
  const scheduling::SchedulerProgress& p = scheduler_.progress();
  auto* e = s.mutable_evaluations();
  e->set_done(p.evaluations_done);
  e->set_planned(accounting::PlannedEvaluations(config_));
  e->set_failed(p.evaluations_failed);
  e->set_reused(p.evaluations_reused);
  e->set_this_session(p.evaluations_done - done_at_start_);
  const double window = std::chrono::duration<double>(now - samples_.front().first).count();
  const double recent = window > 0 ? (p.evaluations_done - samples_.front().second) / window : 0;
  const double session = std::chrono::duration<double>(now - started_).count();
  s.set_evals_per_second_last_minute(recent);
  s.set_evals_per_second_overall(session > 0 ? e->this_session() / session : 0);
  const std::uint64_t left = e->planned() > e->done() ? e->planned() - e->done() : 0;
  s.set_eta_seconds(state == v1::RUN_STATE_FINISHED ? 0 : recent > 0 ? left / recent : -1);
}

// Stage progress per encoding, in the config's encoding order.
void ProgressReporter::AddStages(v1::RunStatus& s) const {
  using Key = std::pair<v1::Encoding, jobs::Stage>;
  std::map<Key, v1::StageProgress> stages;
  std::map<Key, bool> any_unfinished;
  for (const auto& job : scheduler_.jobs()) {
    const Key key{job->encoding(), job->stage()};
    auto& st = stages[key];
    st.set_runs_started(st.runs_started() + 1);
    if (job->Finished()) {
      st.set_runs_finished(st.runs_finished() + 1);
      continue;
    }
    const std::uint64_t g = job->batch_number();
    if (!any_unfinished[key] || g < st.generation_min()) st.set_generation_min(g);
    st.set_generation_max(std::max<std::uint64_t>(st.generation_max(), g));
    any_unfinished[key] = true;
  }
  const auto& tallies = scheduler_.progress().tallies;
  for (int e : config_.encodings()) {
    const auto encoding = static_cast<v1::Encoding>(e);
    for (jobs::Stage stage : jobs::kStages) {
      const std::uint32_t planned = PlannedRuns(config_, stage);
      if (planned == 0) continue;
      v1::StageProgress st = stages[{encoding, stage}];
      st.set_stage(jobs::StageName(stage));
      st.set_encoding(std::string(genome::EncodingName(encoding)));
      st.set_runs_total(planned);
      if (stage == jobs::Stage::kEvolution) st.set_generations(config_.evolution().generations());
      if (stage == jobs::Stage::kRecovery) st.set_generations(config_.recovery().generations());
      const auto tally = tallies.find({stage, encoding});
      if (tally != tallies.end()) {
        st.set_tasks(tally->second.tasks);
        st.set_reused(tally->second.reused);
      }
      *s.add_stages() = st;
    }
  }
}

// The workers the broker knows and its counters.
void ProgressReporter::AddCluster(v1::RunStatus& s) const {
  for (const auto& w : broker_.Workers()) {
    auto* ws = s.add_workers();
    ws->set_host(w.description);
    ws->set_in_flight(static_cast<std::uint32_t>(w.in_flight));
    ws->set_capacity(w.capacity);
    ws->set_last_heard_seconds(w.last_heard_seconds);
  }
  auto* b = s.mutable_broker();
  b->set_outstanding(broker_.outstanding());
  b->set_queued(broker_.queued());
  b->set_resent(broker_.stats().resent);
  b->set_workers_lost(broker_.stats().workers_lost);
  b->set_refused(broker_.stats().refused);
  b->set_malformed(broker_.stats().malformed);
  b->set_duplicates(broker_.stats().duplicates);
}

std::string ProgressReporter::Line(const v1::RunStatus& s) const {
  struct Count {
    std::uint32_t finished = 0, total = 0, started = 0;
    std::uint64_t lowest = UINT64_MAX, highest = 0;
  };
  std::map<std::string, Count> by_stage;
  for (const auto& st : s.stages()) {
    auto& c = by_stage[st.stage()];
    c.finished += st.runs_finished();
    c.total += st.runs_total();
    c.started += st.runs_started();
    if (st.runs_started() > st.runs_finished()) {
      c.lowest = std::min(c.lowest, st.generation_min());
      c.highest = std::max(c.highest, st.generation_max());
    }
  }
  std::string runs;
  for (jobs::Stage stage : jobs::kStages) {
    auto it = by_stage.find(jobs::StageName(stage));
    if (it == by_stage.end() || it->second.started == 0) continue;
    const Count& c = it->second;
    runs += fmt::format(" {} {}/{}", jobs::StageName(stage), c.finished, c.total);
    if (jobs::IsGenerational(stage) && c.lowest != UINT64_MAX)
      runs +=
          c.lowest == c.highest ? fmt::format(" (gen {})", c.lowest) : fmt::format(" (gen {}-{})", c.lowest, c.highest);
  }
  const auto& e = s.evaluations();
  return fmt::format("evals {}/{} ({:.1f}%, {:.1f}% reused) | {:.1f} evals/s | {} workers | runs done:{} | ETA {}",
                     e.done(), e.planned(), 100.0 * e.done() / std::max<std::uint64_t>(e.planned(), 1),
                     100.0 * e.reused() / std::max<std::uint64_t>(e.done(), 1), s.evals_per_second_last_minute(),
                     s.workers_size(), runs, FormatDuration(s.eta_seconds()));
}

void ProgressReporter::WriteStatus(const v1::RunStatus& status) const {
  // Atomic (rename) but not fsynced: a status is rewritten every few seconds and worth nothing after a crash.
  const auto path = run_dir_ / "status.json";
  const auto temporary = run_dir_ / "status.json.tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << util::ToJson(status);
    if (!out) {
      spdlog::warn("cannot write {}", temporary.string());
      return;
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) spdlog::warn("cannot replace {}: {}", path.string(), error.message());
}

void ProgressReporter::operator()(const scheduling::SchedulerProgress&) {
  const auto now = std::chrono::steady_clock::now();
  const v1::RunStatus status = Status(v1::RUN_STATE_RUNNING);
  const std::string line = Line(status);
  if (console_) console_->ShowProgress(line);
  const auto since = [now](auto t) { return std::chrono::duration<double>(now - t).count(); };
  if (last_status_ == decltype(last_status_){} || since(last_status_) >= kStatusIntervalSeconds) {
    WriteStatus(status);
    last_status_ = now;
  }
  if (last_log_ == decltype(last_log_){} || since(last_log_) >= kLogProgressIntervalSeconds) {
    spdlog::info("{}", line);
    last_log_ = now;
  }
}

void ProgressReporter::Finish(v1::RunState state) {
  const v1::RunStatus status = Status(state);
  if (console_) console_->ShowProgress("");
  spdlog::info("{}", Line(status));
  WriteStatus(status);
}

}  // namespace evosig::run
