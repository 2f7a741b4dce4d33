#include "master/commands/status_command.h"

#include <fmt/format.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <ctime>

#include "common/util/host_name.h"
#include "common/util/proto_io.h"
#include "master/run/progress.h"

namespace evosig::commands {
namespace {

std::string LocalTime(double unix_seconds) {
  const std::time_t t = static_cast<std::time_t>(unix_seconds);
  std::tm tm{};
  localtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &tm);
  return text;
}

const char* StateName(v1::RunState state) {
  switch (state) {
    case v1::RUN_STATE_RUNNING:
      return "running";
    case v1::RUN_STATE_STOPPED:
      return "stopped (resumable)";
    case v1::RUN_STATE_FINISHED:
      return "finished";
    default:
      return "unknown";
  }
}

// Seconds with a tenth under a minute, then as FormatDuration writes them.
std::string FormatHeardAge(double seconds) {
  return seconds < 60 ? fmt::format("{:.1f} s", seconds) : run::FormatDuration(seconds);
}

}  // namespace

bool StatusIsStale(const v1::RunStatus& s, double now_unix) {
  if (s.state() != v1::RUN_STATE_RUNNING) return false;
  const double limit = std::max(kStaleMinimumSeconds, kStaleIntervals * s.update_interval_seconds());
  if (now_unix - s.updated_unix() > limit) return true;
  // On the master's own host a vanished process is known at once.
  return s.host() == util::HostName() && s.pid() > 0 && kill(static_cast<pid_t>(s.pid()), 0) != 0 && errno == ESRCH;
}

std::string FormatStatus(const v1::RunStatus& s, double now) {
  std::string out;
  const double age = now - s.updated_unix();
  const bool stale = StatusIsStale(s, now);
  out += fmt::format("experiment '{}' in {}\n", s.experiment(), s.run_dir());
  if (s.surrogate()) out += "SURROGATE evaluation (a rehearsal): no result of this run is physics\n";
  if (stale)
    out += fmt::format(
        "state:       NOT RUNNING: the status says running but was last written {} ago ({}) by pid {} on {};\n"
        "             the master was killed or its machine stopped. `evosig-master resume {}` continues from the\n"
        "             last checkpoint.\n",
        run::FormatDuration(age), LocalTime(s.updated_unix()), s.pid(), s.host(), s.run_dir());
  else
    out += fmt::format("state:       {} (updated {} ago, {}; master pid {} on {})\n", StateName(s.state()),
                       run::FormatDuration(age), LocalTime(s.updated_unix()), s.pid(), s.host());
  if (s.state() == v1::RUN_STATE_STOPPED)
    out += fmt::format("             continue with `evosig-master resume {}`\n", s.run_dir());
  const auto& e = s.evaluations();
  out +=
      fmt::format("evaluations: {} of {} ({:.1f}%), {} reused ({:.1f}%, not evaluated), {} failed; {} this session\n",
                  e.done(), e.planned(), 100.0 * e.done() / std::max<std::uint64_t>(e.planned(), 1), e.reused(),
                  100.0 * e.reused() / std::max<std::uint64_t>(e.done(), 1), e.failed(), e.this_session());
  out += fmt::format("rate:        {:.1f} evals/s over the last minute, {:.1f} overall (this session, {})\n",
                     s.evals_per_second_last_minute(), s.evals_per_second_overall(),
                     run::FormatDuration(s.updated_unix() - s.started_unix()));
  if (s.state() == v1::RUN_STATE_RUNNING && !stale)
    out += fmt::format("ETA:         {}\n", s.eta_seconds() < 0 ? "?" : run::FormatDuration(s.eta_seconds()));
  if (s.has_last_checkpoint())
    out += fmt::format("checkpoint:  #{} written {} ({} ago)\n", s.last_checkpoint().sequence(),
                       LocalTime(s.last_checkpoint().written_unix()),
                       run::FormatDuration(now - s.last_checkpoint().written_unix()));
  out += "stages (runs finished/total; generations being made):\n";
  for (const auto& st : s.stages()) {
    out += fmt::format("  {:<10} {:<8} {:>3}/{:<3}", st.stage(), st.encoding(), st.runs_finished(), st.runs_total());
    if (st.runs_started() > st.runs_finished() && st.generations() > 0)
      out += st.generation_min() == st.generation_max()
                 ? fmt::format("  gen {} of {}", st.generation_min(), st.generations())
                 : fmt::format("  gen {}-{} of {}", st.generation_min(), st.generation_max(), st.generations());
    else if (st.runs_started() < st.runs_total() && st.runs_started() == st.runs_finished())
      out += st.runs_started() == 0 ? "  waiting" : "";
    out += '\n';
  }
  // last_heard_seconds is as of the status write: the age a reader needs is from now.
  out += fmt::format("workers:     {}{}\n", s.workers_size(),
                     s.state() == v1::RUN_STATE_RUNNING || s.workers_size() == 0 ? "" : " (when the master stopped)");
  for (const auto& w : s.workers())
    out += fmt::format("  {:<32} {}/{} in flight, heard {} ago\n", w.host(), w.in_flight(), w.capacity(),
                       FormatHeardAge(w.last_heard_seconds() + std::max(0.0, age)));
  const auto& b = s.broker();
  out += fmt::format("tasks:       {} outstanding ({} queued); {} resent, {} workers lost, {} refused, {} malformed\n",
                     b.outstanding(), b.queued(), b.resent(), b.workers_lost(), b.refused(), b.malformed());
  if (s.recent_failures_size() > 0) {
    out += "recent failures (given up on, recorded dead):\n";
    for (const auto& f : s.recent_failures()) out += fmt::format("  {}: {}\n", f.job(), f.reason());
  }
  return out;
}

int StatusCommand(const std::filesystem::path& run_dir) {
  const auto path = run_dir / "status.json";
  if (!std::filesystem::exists(path)) {
    spdlog::error("{} has no status.json: no master has run there yet", run_dir.string());
    return 2;
  }
  v1::RunStatus status;
  try {
    status = util::ReadJsonFile<v1::RunStatus>(path.string());
  } catch (const std::exception& e) {
    spdlog::error("cannot read {}: {}", path.string(), e.what());
    return 2;
  }
  const double now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  std::fputs(FormatStatus(status, now).c_str(), stdout);
  return status.state() == v1::RUN_STATE_RUNNING && !StatusIsStale(status, now) ? 0 : 1;
}

}  // namespace evosig::commands
