// evosig-master: runs an experiment (NSGA-II and the analysis stages) over a cluster of workers.
//   run     start an experiment from a preset or a config file
//   resume  continue one from its newest valid checkpoint
//   report  rebuild the statistics and the HTML report of a run directory
//   status  print what a running (or stopped) experiment is doing, from DIR/status.json
//   replay  evaluate one individual of a run again, exactly, with its full trace
//   plan    the cost of an experiment before it runs: evaluations, core-hours, wall time, disk, memory
//   merge   join the parts of one experiment split by encoding over several masters into one analysis
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <thread>

#include "common/util/stderr_logger.h"
#include "master/commands/merge_command.h"
#include "master/commands/status_command.h"
#include "master/config/config.h"
#include "master/plan/plan_command.h"
#include "master/replay/replay.h"
#include "master/report/report_command.h"
#include "master/report/report_script.h"
#include "master/run/local_workers.h"
#include "master/run/runner.h"

namespace {

using namespace evosig;

// The options run and resume share: where to serve workers and which to start locally.
void AddServeOptions(CLI::App* cmd, run::ServeOptions& o) {
  cmd->add_option("--bind", o.bind, "Endpoint workers connect to")->capture_default_str();
  cmd->add_option("--local-workers", o.local_workers, "Worker processes to start on this machine")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--worker-bin", o.worker_binary, "The evosig-worker binary for local workers")->capture_default_str();
  cmd->add_flag("--curve", o.curve, "Encrypt and authenticate workers with CURVE keys in DIR/keys");
  cmd->add_flag("--insecure", o.insecure, "Allow a non-loopback bind without authentication (trusted networks only)");
  cmd->add_flag("!--no-report", o.report, "Do not write the report at the end");
  cmd->add_option("--python", o.python, "Interpreter with matplotlib for the report")->capture_default_str();
}

// Where an experiment's config comes from: --preset NAME or --config FILE (one of them).
struct ExperimentSource {
  std::string preset, config_file;

  void AddOptions(CLI::App* cmd) {
    auto* preset_opt =
        cmd->add_option("--preset", preset, "smoke, demo or paper")->check(CLI::IsMember(config::PresetNames()));
    auto* config_opt =
        cmd->add_option("--config", config_file, "ExperimentConfig in protobuf text format")->check(CLI::ExistingFile);
    preset_opt->excludes(config_opt);
  }
  // The validated config; InvalidConfig when neither was given or it is bad.
  v1::ExperimentConfig Load() const {
    if (preset.empty() && config_file.empty()) throw config::InvalidConfig("give --preset NAME or --config FILE");
    v1::ExperimentConfig config = config_file.empty() ? config::Preset(preset) : config::LoadConfigFile(config_file);
    config::ValidateConfig(config);
    return config;
  }
};

// Runs `body`, mapping exceptions to exit codes with a clear message.
template <typename F>
int Guarded(F&& body) {
  try {
    return body();
  } catch (const config::InvalidConfig& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  util::LogToStderr("evosig-master");  // run and resume add the log file
  CLI::App app{"evosig master: the evolvability-signature experiments of Tarapore & Mouret (2015)"};
  app.require_subcommand(1);
  int exit_code = 0;

  run::ServeOptions serve;
  serve.local_workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  serve.worker_binary = run::DefaultWorkerBinary();

  ExperimentSource run_source;
  CLI::App* run_cmd = app.add_subcommand("run", "Run an experiment from a preset or a config file");
  run_source.AddOptions(run_cmd);
  run_cmd->add_option("--out", serve.out, "Run directory (must not hold a run yet)")->required();
  AddServeOptions(run_cmd, serve);
  bool surrogate = false;
  run_cmd->add_flag("--surrogate", surrogate,
                    "Rehearsals only: answer every task with the surrogate evaluation (a hash of the genome), not "
                    "physics; recorded in the config, status, usage, results and report");
  run_cmd->callback([&] {
    exit_code = Guarded([&] {
      v1::ExperimentConfig config = run_source.Load();
      if (surrogate) config.set_surrogate(true);
      return run::RunExperiment(config, serve);
    });
  });

  std::string resume_config;
  CLI::App* resume_cmd = app.add_subcommand("resume", "Continue a run from its newest valid checkpoint");
  resume_cmd->add_option("dir", serve.out, "Run directory")->required();
  resume_cmd->add_option("--config", resume_config, "A changed config (only safe changes are accepted)")
      ->check(CLI::ExistingFile);
  AddServeOptions(resume_cmd, serve);
  resume_cmd->callback([&] { exit_code = Guarded([&] { return run::ResumeExperiment(serve, resume_config); }); });

  std::filesystem::path report_dir;
  std::string python = report::kDefaultPython;
  CLI::App* report_cmd = app.add_subcommand("report", "Recompute the statistics and write DIR/report/index.html");
  report_cmd->add_option("dir", report_dir, "Run directory")->required()->check(CLI::ExistingDirectory);
  report_cmd->add_option("--python", python, "Interpreter with matplotlib")->capture_default_str();
  report_cmd->callback([&] { exit_code = Guarded([&] { return report::ReportCommand(report_dir, python); }); });

  commands::MergeOptions merge;
  merge.python = report::kDefaultPython;
  CLI::App* merge_cmd = app.add_subcommand(
      "merge", "Join the finished parts of one experiment split by encoding over several masters into one analysis");
  merge_cmd->add_option("out", merge.out, "New run directory for the whole experiment")->required();
  merge_cmd->add_option("dirs", merge.parts, "The parts' run directories")->required()->check(CLI::ExistingDirectory);
  merge_cmd
      ->add_option("--config", merge.config_file,
                   "The whole experiment's config: its encodings' order, and a check of every part against it")
      ->check(CLI::ExistingFile);
  merge_cmd->add_flag("!--no-report", merge.report, "Do not write the report");
  merge_cmd->add_option("--python", merge.python, "Interpreter with matplotlib for the report")->capture_default_str();
  merge_cmd->callback([&] { exit_code = Guarded([&] { return commands::MergeCommand(merge); }); });

  std::filesystem::path status_dir;
  CLI::App* status_cmd = app.add_subcommand("status", "Print DIR/status.json readably: a running master's progress");
  status_cmd->add_option("dir", status_dir, "Run directory")->required()->check(CLI::ExistingDirectory);
  status_cmd->callback([&] { exit_code = Guarded([&] { return commands::StatusCommand(status_dir); }); });

  std::filesystem::path replay_dir;
  std::string replay_what;
  replay::ReplayOptions replay;
  std::vector<std::uint32_t> replay_damage;
  CLI::App* replay_cmd = app.add_subcommand(
      "replay", "Evaluate one individual of a run again, write its trace, and check it against the stored row");
  replay_cmd->add_option("dir", replay_dir, "Run directory")->required()->check(CLI::ExistingDirectory);
  replay_cmd
      ->add_option("what", replay_what,
                   "supg/3 (champion), supg/3/k=1/17 (signature mutant), supg/3/scenario=2/best (recovery) "
                   "or a genome file")
      ->required();
  replay_cmd->add_option("--trace", replay.trace_file, "Trace CSV (default DIR/replays/NAME.trace.csv)");
  replay_cmd->add_option("--result", replay.result_file, "Result JSON (default DIR/replays/NAME.result.json)");
  replay_cmd->add_option("--damage", replay_damage, "A genome file only: removed legs, e.g. 1,4")
      ->delimiter(',')
      ->check(CLI::Range(0, 5));
  replay_cmd->add_option("--seed", replay.genome_file_task.seed, "A genome file only: the ODE seed")
      ->capture_default_str();
  replay_cmd->callback([&] {
    replay.genome_file_task.removed_legs = replay_damage;
    exit_code = Guarded([&] { return replay::ReplayCommand(replay_dir, replay_what, replay); });
  });

  ExperimentSource plan_source;
  plan::PlanOptions plan;
  CLI::App* plan_cmd = app.add_subcommand(
      "plan", "The bill of an experiment: evaluations per stage, core-hours, wall time, disk, memory, Slurm array");
  plan_source.AddOptions(plan_cmd);
  auto* cores_opt = plan_cmd->add_option("--cores", plan.request.cores, "Wall time on this many cores")
                        ->check(CLI::Range(1u, 10000000u));
  auto* hours_opt = plan_cmd->add_option("--hours", plan.request.hours, "The cores needed to finish in this time")
                        ->check(CLI::PositiveNumber);
  cores_opt->excludes(hours_opt);
  plan_cmd->add_option("--calibrate", plan.calibrate_seconds, "Seconds of calibration on one core")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  plan_cmd
      ->add_option("--run", plan.run,
                   "A finished run whose reuse share, steps per evaluation, champions and sizes to measure")
      ->check(CLI::ExistingDirectory);
  plan_cmd->add_flag("--json", plan.json, "Print the plan as JSON (proto/usage.proto CostPlan)");
  plan_cmd->callback([&] { exit_code = Guarded([&] { return plan::RunPlan(plan_source.Load(), plan); }); });

  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
