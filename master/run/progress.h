// What a running master tells about itself: DIR/status.json (every few seconds, atomically), the
// progress line (in place on a terminal, every second) and the same line in the log every 30 s.
#pragma once

#include <chrono>
#include <deque>
#include <filesystem>
#include <memory>
#include <string>

#include "master/cluster/broker.h"
#include "master/run/checkpointer.h"
#include "master/run/console_sink.h"
#include "master/scheduling/scheduler.h"
#include "proto/status.pb.h"

namespace evosig::run {

inline constexpr double kStatusIntervalSeconds = 2;
inline constexpr double kLogProgressIntervalSeconds = 30;

class ProgressReporter {
 public:
  // `console` may be null (no in-place line).
  ProgressReporter(const std::filesystem::path& run_dir, const v1::ExperimentConfig& config,
                   const cluster::Broker& broker, const scheduling::Scheduler& scheduler,
                   const Checkpointer& checkpointer, std::shared_ptr<ConsoleSink> console);
  ~ProgressReporter();

  // Called about once a second by the scheduler.
  void operator()(const scheduling::SchedulerProgress& progress);
  // The last status.json, with the run's final state (stopped or finished).
  void Finish(v1::RunState state);

  v1::RunStatus Status(v1::RunState state);

 private:
  void AddEvaluations(v1::RunState state, std::chrono::steady_clock::time_point now, v1::RunStatus& s) const;
  void AddStages(v1::RunStatus& s) const;
  void AddCluster(v1::RunStatus& s) const;
  std::string Line(const v1::RunStatus& status) const;
  void WriteStatus(const v1::RunStatus& status) const;

  std::filesystem::path run_dir_;
  const v1::ExperimentConfig& config_;
  const cluster::Broker& broker_;
  const scheduling::Scheduler& scheduler_;
  const Checkpointer& checkpointer_;
  std::shared_ptr<ConsoleSink> console_;
  std::uint64_t done_at_start_;
  std::chrono::steady_clock::time_point started_;
  std::chrono::system_clock::time_point started_wall_;
  std::chrono::steady_clock::time_point last_status_{}, last_log_{};
  std::deque<std::pair<std::chrono::steady_clock::time_point, std::uint64_t>> samples_;  // the last minute
};

// "1h02m", "3m05s", "12s"; "?" when unknown.
std::string FormatDuration(double seconds);

}  // namespace evosig::run
