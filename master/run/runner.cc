#include "master/run/runner.h"

#include <fmt/format.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
#include <deque>
#include <fstream>

#include "common/eval/surrogate.h"
#include "common/sim/settings.h"
#include "common/transport/curve_keys.h"
#include "common/transport/protocol.h"
#include "common/util/atomic_file.h"
#include "common/util/disk_full.h"
#include "master/accounting/planned_tasks.h"
#include "master/accounting/usage_file.h"
#include "master/checkpoint/checkpoint_file.h"
#include "master/cluster/bind_address.h"
#include "master/cluster/broker.h"
#include "master/cluster/zap_authenticator.h"
#include "master/config/config.h"
#include "master/config/config_changes.h"
#include "master/config/context.h"
#include "master/jobs/evolution_job.h"
#include "master/jobs/job_restore.h"
#include "master/jobs/results_merge.h"
#include "master/report/report_command.h"
#include "master/report/report_script.h"
#include "master/run/checkpointer.h"
#include "master/run/local_workers.h"
#include "master/run/progress.h"
#include "master/scheduling/scheduler.h"

namespace evosig::run {
namespace {

std::atomic<bool> g_stop{false};
void OnStopSignal(int) { g_stop = true; }

std::shared_ptr<ConsoleSink> SetUpLogging(const std::filesystem::path& log_dir) {
  std::filesystem::create_directories(log_dir);
  auto console = std::make_shared<ConsoleSink>(isatty(STDERR_FILENO) == 1);
  auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>((log_dir / "master.log").string());
  auto logger = std::make_shared<spdlog::logger>("evosig", spdlog::sinks_init_list{console, file});
  logger->flush_on(spdlog::level::info);
  // A full disk also fails the log file: the console (the first sink, already written) keeps every
  // line, so spdlog's own complaint about the file would only bury the one error that matters.
  logger->set_error_handler([](const std::string&) {});
  spdlog::set_default_logger(logger);
  return console;
}

// What this incarnation consumed, once its local workers are reaped (their CPU time is then known).
void RecordUsage(const ServeOptions& options, const scheduling::SchedulerProgress& before,
                 const scheduling::SchedulerProgress& p, bool finished, double incarnation_seconds,
                 const Checkpointer& checkpointer, bool surrogate) {
  v1::RunUsage usage;
  usage.set_finished(finished);
  usage.set_evaluations_done(p.evaluations_done);
  usage.set_evaluations_reused(p.evaluations_reused);
  usage.set_evaluations_failed(p.evaluations_failed);
  accounting::SaveTallies(p.tallies, usage.mutable_tallies());
  usage.set_elapsed_seconds(checkpointer.elapsed_seconds());
  usage.set_local_workers(static_cast<std::uint32_t>(options.local_workers));
  usage.set_local_worker_cpu_seconds(accounting::ReapedChildrenCpuSeconds());
  usage.set_incarnation_evaluated((p.evaluations_done - before.evaluations_done) -
                                  (p.evaluations_reused - before.evaluations_reused));
  usage.set_incarnation_seconds(incarnation_seconds);
  usage.set_checkpoint_bytes(checkpointer.last_bytes());
  usage.set_master_peak_rss_bytes(accounting::PeakResidentBytes());
  usage.set_surrogate(surrogate);
  accounting::WriteUsage(options.out, usage);
}

// Serves one incarnation of the master: from the jobs in `scheduler` to the end or to a signal.
int ServeIncarnation(std::shared_ptr<const config::ExperimentContext> context, const ServeOptions& options,
                     cluster::Broker& broker, scheduling::Scheduler& scheduler, Checkpointer& checkpointer,
                     std::shared_ptr<ConsoleSink> console) {
  const auto& config = context->config;
  const auto& out = options.out;
  LocalWorkers workers;
  std::vector<std::string> worker_keys;
  if (options.curve)
    worker_keys = {"--master-key", (out / "keys" / "master.pub").string(), "--key",
                   (out / "keys" / "local-worker.key").string()};
  if (config.surrogate()) worker_keys.push_back("--surrogate");
  workers.Start(options.worker_binary, broker.endpoint(), options.local_workers, out / "log", worker_keys);

  const auto started = std::chrono::steady_clock::now();
  const scheduling::SchedulerProgress before = scheduler.progress();
  const std::uint64_t done_before = before.evaluations_done;
  checkpointer.Write(scheduler, scheduler.progress());  // resumable from the first second
  if (scheduler.reusing())
    spdlog::info("reusing known results of identical tasks (cluster.reuse_evaluations, exact under dWorldStep)");
  else if (config.cluster().reuse_evaluations())
    spdlog::info("not reusing results: the stepper draws random numbers, so only dWorldStep's are exact");
  ProgressReporter progress(out, config, broker, scheduler, checkpointer, console);
  const auto outcome = scheduler.Run(g_stop, std::ref(progress), [&](const scheduling::SchedulerProgress& p) {
    checkpointer.MaybeWrite(scheduler, p);
  });
  checkpointer.Write(scheduler, scheduler.progress());

  if (outcome == scheduling::Scheduler::Outcome::kStopped) {
    progress.Finish(v1::RUN_STATE_STOPPED);
    // Remote workers are not told to stop: to them the master's absence is a pause.
    spdlog::warn("stopped by a signal after a checkpoint; continue with `evosig-master resume {}`", out.string());
    broker.TellWorkersRestarting("stopped by a signal after a checkpoint");
    workers.Stop();
    RecordUsage(options, before, scheduler.progress(), false,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), checkpointer,
                config.surrogate());
    return 0;
  }
  jobs::MergeResults(*context);
  progress.Finish(v1::RUN_STATE_FINISHED);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const auto& p = scheduler.progress();
  spdlog::info(
      "all stages finished: {} evaluations ({} reused, {} failed); this session {} in {:.2f} s ({:.1f} evals/s); "
      "results in {}",
      p.evaluations_done, p.evaluations_reused, p.evaluations_failed, p.evaluations_done - done_before, seconds,
      (p.evaluations_done - done_before) / std::max(seconds, 1e-9), (out / "results").string());
  broker.ShutdownWorkers("the experiment is finished");
  workers.Stop();
  RecordUsage(options, before, p, true, seconds, checkpointer, config.surrogate());
  if (!options.report) return 0;
  const int report = report::ReportCommand(out, options.python);
  if (report == 0) spdlog::info("report: {}", (out / "report" / "index.html").string());
  return report;
}

// A full disk stops the master with one error naming the file, the space it needed and the
// checkpoint to resume from. Nothing more is written: no checkpoint (the part files may hold rows
// past the last one, which resume cuts off), no status, no usage.
int Serve(std::shared_ptr<const config::ExperimentContext> context, const ServeOptions& options,
          cluster::Broker& broker, scheduling::Scheduler& scheduler, Checkpointer& checkpointer,
          std::shared_ptr<ConsoleSink> console) {
  try {
    return ServeIncarnation(std::move(context), options, broker, scheduler, checkpointer, std::move(console));
  } catch (const util::DiskFull& e) {
    const auto checkpoints = checkpoint::CheckpointFiles(options.out / "checkpoint");
    spdlog::error(
        "{}. Stopped without writing anything more: the newest valid checkpoint is {} and every finished "
        "result file is whole. Free space there and continue with `evosig-master resume {}`",
        e.what(), checkpoints.empty() ? std::string("(none)") : checkpoints.back().second.string(),
        options.out.string());
    return 1;
  }
}

// The master's CURVE keys (made on first start) and a key for its local workers, authorized.
std::string EnsureCurveKeys(const std::filesystem::path& keys) {
  std::filesystem::create_directories(keys / "authorized");
  if (!std::filesystem::exists(keys / "master.key"))
    transport::WriteKeyPair(keys / "master", transport::GenerateCurveKeyPair());
  if (!std::filesystem::exists(keys / "local-worker.key")) {
    const auto local = transport::GenerateCurveKeyPair();
    transport::WriteKeyPair(keys / "local-worker", local);
    transport::WriteKeyPair(keys / "authorized" / "local-worker", {local.public_key, ""});
    std::filesystem::remove(keys / "authorized" / "local-worker.key");
  }
  return transport::ReadKeyFile(keys / "master.key");
}

// A master's network front: the ZAP handler (with CURVE) and the broker. Refuses to listen
// beyond loopback without authentication unless told --insecure.
struct Front {
  std::unique_ptr<cluster::ZapAuthenticator> zap;
  std::unique_ptr<cluster::Broker> broker;
};

void CheckBindPolicy(const ServeOptions& options) {
  if (!options.curve && !options.insecure && !cluster::IsLoopbackEndpoint(options.bind))
    throw config::InvalidConfig("refusing to bind " + options.bind +
                                " without authentication: pass --curve (workers then need "
                                "keys, see docs/deployment.md) or, on a trusted network only, --insecure");
}

Front StartFront(zmq::context_t& zmq_context, const v1::ExperimentConfig& config, const ServeOptions& options) {
  cluster::BrokerSettings settings = config::BrokerSettingsOf(config);
  settings.bind = options.bind;
  settings.expected_build_id = transport::BuildId();
  settings.expected_settings_hash = eval::EvaluatorSettingsHash(config.surrogate());
  settings.surrogate = config.surrogate();
  Front front;
  if (options.curve) {
    settings.curve_secret_key = EnsureCurveKeys(options.out / "keys");
    front.zap = std::make_unique<cluster::ZapAuthenticator>(zmq_context, options.out / "keys" / "authorized");
  }
  front.broker = std::make_unique<cluster::Broker>(zmq_context, settings);
  util::WriteFileAtomically(options.out / "master.endpoint", front.broker->endpoint() + "\n");
  spdlog::info("experiment '{}' ({} encodings x {} replicates) in {}; workers connect to {}{}", config.name(),
               config.encodings_size(), config.replicates(), options.out.string(), front.broker->endpoint(),
               options.curve ? " with CURVE (master key: " + (options.out / "keys" / "master.pub").string() + ")" : "");
  if (config.surrogate())
    spdlog::warn(
        "SURROGATE run: tasks are answered by the surrogate evaluation, not physics (rehearsals only); "
        "only workers started with --surrogate may join");
  return front;
}

void CatchStopSignals() {
  std::signal(SIGTERM, OnStopSignal);
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGUSR1, OnStopSignal);
}

}  // namespace

int RunExperiment(const v1::ExperimentConfig& config, const ServeOptions& options) {
  CheckBindPolicy(options);
  const auto& out = options.out;
  if (std::filesystem::exists(out / "config.textproto") || std::filesystem::exists(out / "checkpoint")) {
    spdlog::error("{} already holds a run; use `evosig-master resume {}` to continue it", out.string(), out.string());
    return 2;
  }
  std::filesystem::create_directories(out / "results" / "parts");
  auto console = SetUpLogging(out / "log");
  CatchStopSignals();
  util::WriteFileAtomically(out / "config.textproto", config::ConfigToText(config));
  if (config.surrogate())
    util::WriteFileAtomically(out / "results" / eval::kSurrogateMarkerFile, eval::kSurrogateMarkerText);
  auto context = std::make_shared<const config::ExperimentContext>(config, out);
  zmq::context_t zmq_context(1);
  auto front = StartFront(zmq_context, config, options);
  cluster::Broker& broker = *front.broker;
  scheduling::Scheduler scheduler(broker, context->config, config.seed());
  for (int e : config.encodings())
    for (std::uint32_t r = 0; r < config.replicates(); ++r)
      scheduler.Add(std::make_unique<jobs::EvolutionJob>(context, static_cast<v1::Encoding>(e), r));
  Checkpointer checkpointer(out, context->config, nullptr);
  return Serve(context, options, broker, scheduler, checkpointer, console);
}

int ResumeExperiment(const ServeOptions& options, const std::string& config_file) {
  const auto started = std::chrono::steady_clock::now();
  CheckBindPolicy(options);
  const auto& out = options.out;
  if (!std::filesystem::is_directory(out)) {
    spdlog::error("no run directory {}", out.string());
    return 2;
  }
  auto console = SetUpLogging(out / "log");
  CatchStopSignals();
  v1::Checkpoint checkpoint;
  try {
    checkpoint = checkpoint::LoadNewestCheckpoint(out / "checkpoint");
    config::ValidateConfig(checkpoint.config());
  } catch (const std::exception& e) {
    spdlog::error("cannot resume {}: {}", out.string(), e.what());
    return 2;
  }
  v1::ExperimentConfig config = checkpoint.config();
  if (!config_file.empty()) {
    const v1::ExperimentConfig wanted = config::LoadConfigFile(config_file);  // InvalidConfig reaches main
    for (const auto& path : config::ResumeConfigChanges(checkpoint, wanted))
      spdlog::warn("resume with a changed config: {}", path);
    config = wanted;
    util::WriteFileAtomically(out / "config.textproto", config::ConfigToText(config));
  }
  spdlog::info("resuming from checkpoint {} ({} evaluations done)", checkpoint.sequence(),
               checkpoint.evaluations_done());
  auto context = std::make_shared<const config::ExperimentContext>(config, out);
  zmq::context_t zmq_context(1);
  auto front = StartFront(zmq_context, config, options);
  cluster::Broker& broker = *front.broker;
  scheduling::Scheduler scheduler(broker, context->config, config.seed());
  try {
    for (const auto& state : checkpoint.jobs())
      scheduler.Add(jobs::RestoreJob(context, state), {state.partial().begin(), state.partial().end()});
  } catch (const std::exception& e) {
    spdlog::error("cannot resume {}: the checkpoint does not fit the experiment: {}", out.string(), e.what());
    return 2;
  }
  scheduling::SchedulerProgress progress;
  progress.evaluations_done = checkpoint.evaluations_done();
  progress.evaluations_failed = checkpoint.evaluations_failed();
  progress.evaluations_reused = checkpoint.evaluations_reused();
  try {
    progress.tallies = accounting::LoadTallies(checkpoint.tallies());
  } catch (const std::exception& e) {
    spdlog::error("cannot resume {}: {}", out.string(), e.what());
    return 2;
  }
  scheduler.set_progress(progress);
  spdlog::info("checkpoint {} loaded and {} jobs restored in {:.2f} s", checkpoint.sequence(), checkpoint.jobs_size(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  Checkpointer checkpointer(out, context->config, &checkpoint);
  // Every job and partial result is now the scheduler's: the parsed checkpoint (at the paper's width
  // a few tens of MB as messages) would otherwise be held for the whole session. Swapped out, not
  // Clear()ed, since a cleared repeated field keeps its elements allocated.
  v1::Checkpoint().Swap(&checkpoint);
  return Serve(context, options, broker, scheduler, checkpointer, console);
}

}  // namespace evosig::run
