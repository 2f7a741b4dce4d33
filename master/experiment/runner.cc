#include "experiment/runner.h"

#include <csignal>
#include <deque>
#include <fstream>

#include <fmt/format.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "analysis/report_runner.h"
#include "cluster/broker.h"
#include "experiment/config.h"
#include "experiment/context.h"
#include "experiment/evolution_job.h"
#include "experiment/local_workers.h"
#include "experiment/results_merge.h"
#include "experiment/scheduler.h"
#include "sim/settings.h"
#include "transport/protocol.h"

namespace evosig {
namespace {

std::atomic<bool> g_stop{false};
void OnStopSignal(int) { g_stop = true; }

void SetUpLogging(const std::filesystem::path& log_dir) {
  std::filesystem::create_directories(log_dir);
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>((log_dir / "master.log").string());
  auto logger = std::make_shared<spdlog::logger>("evosig", spdlog::sinks_init_list{console, file});
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

std::string Duration(double seconds) {
  if (!(seconds >= 0) || seconds > 1e9) return "?";
  const auto s = static_cast<long long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}h{:02d}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02d}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

// The live progress line: throughput over the last ~10 s, ETA from the remaining evaluations.
class ProgressLine {
 public:
  ProgressLine(std::uint64_t planned, const Broker& broker, const Scheduler& scheduler)
      : planned_(planned), broker_(broker), scheduler_(scheduler) {}

  void operator()(const SchedulerProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    samples_.push_back({now, p.evaluations_done});
    while (samples_.size() > 2 && now - samples_.front().first > std::chrono::seconds(10)) samples_.pop_front();
    const double span = std::chrono::duration<double>(now - samples_.front().first).count();
    const double rate = span > 0 ? (p.evaluations_done - samples_.front().second) / span : 0;
    std::map<std::string, std::pair<int, int>> stages;  // stage -> (finished, known)
    for (const auto& job : scheduler_.jobs()) {
      auto& s = stages[job->stage()];
      s.second++;
      s.first += job->Finished();
    }
    std::string runs;
    for (const char* stage : {"evolution", "signature", "recovery"})
      if (stages.count(stage)) runs += fmt::format(" {} {}/{}", stage, stages[stage].first, stages[stage].second);
    spdlog::info("evals {}/{} ({:.1f}%) | {:.1f} evals/s | {} workers | runs done:{} | ETA {}", p.evaluations_done,
                 planned_, 100.0 * p.evaluations_done / std::max<std::uint64_t>(planned_, 1), rate,
                 broker_.worker_count(), runs, rate > 0 ? Duration((planned_ - p.evaluations_done) / rate) : "?");
  }

 private:
  std::uint64_t planned_;
  const Broker& broker_;
  const Scheduler& scheduler_;
  std::deque<std::pair<std::chrono::steady_clock::time_point, std::uint64_t>> samples_;
};

}  // namespace

int RunExperiment(const RunOptions& options) {
  const auto& out = options.out;
  if (std::filesystem::exists(out / "config.textproto")) {
    spdlog::error("{} already holds a run; use `evosig-master resume {}` to continue it", out.string(), out.string());
    return 2;
  }
  std::filesystem::create_directories(out / "results" / "parts");
  SetUpLogging(out / "log");
  WriteFileAtomically(out / "config.textproto", ConfigToText(options.config));
  std::signal(SIGTERM, OnStopSignal);
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGUSR1, OnStopSignal);

  auto context = std::make_shared<const ExperimentContext>(options.config, out);
  zmq::context_t zmq_context(1);
  BrokerSettings broker_settings = BrokerSettingsOf(options.config);
  broker_settings.bind = options.bind;
  broker_settings.expected_build_id = BuildId();
  broker_settings.expected_settings_hash = SimulationSettingsHash(DefaultSimulationSettings());
  Broker broker(zmq_context, broker_settings);
  WriteFileAtomically(out / "master.endpoint", broker.endpoint() + "\n");
  spdlog::info("experiment '{}' ({} encodings x {} replicates) in {}; workers connect to {}", options.config.name(),
               options.config.encodings_size(), options.config.replicates(), out.string(), broker.endpoint());

  LocalWorkers workers;
  workers.Start(options.worker_binary, broker.endpoint(), options.local_workers, out / "log");

  const auto started = std::chrono::steady_clock::now();
  Scheduler scheduler(broker, options.config, options.config.seed());
  for (int e : options.config.encodings())
    for (std::uint32_t r = 0; r < options.config.replicates(); ++r)
      scheduler.Add(std::make_unique<EvolutionJob>(context, static_cast<v1::Encoding>(e), r));
  ProgressLine progress(PlannedEvaluations(options.config), broker, scheduler);
  const auto outcome = scheduler.Run(g_stop, std::ref(progress));

  if (outcome == Scheduler::Outcome::kStopped) {
    spdlog::warn("stopped by a signal; in-flight evaluations are abandoned");
    broker.ShutdownWorkers("the master stopped");
    workers.Stop();
    return 0;
  }
  MergeResults(*context);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  spdlog::info("all stages finished: {} evaluations ({} failed) in {:.2f} s ({:.1f} evals/s); results in {}",
               scheduler.progress().evaluations_done, scheduler.progress().evaluations_failed, seconds,
               scheduler.progress().evaluations_done / std::max(seconds, 1e-9), (out / "results").string());
  broker.ShutdownWorkers("the experiment is finished");
  workers.Stop();
  if (!options.report) return 0;
  const int report = analysis::RunReport(out, options.python);
  if (report == 0) spdlog::info("report: {}", (out / "report" / "index.html").string());
  return report;
}

}  // namespace evosig
