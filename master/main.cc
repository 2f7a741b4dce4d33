// evosig-master: runs an experiment (NSGA-II and the analysis stages) over a cluster of workers.
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "analysis/report_runner.h"
#include "experiment/config.h"
#include "experiment/local_workers.h"
#include "experiment/runner.h"

int main(int argc, char** argv) {
  using namespace evosig;
  CLI::App app{"evosig master: the evolvability-signature experiments of Tarapore & Mouret (2015)"};
  app.require_subcommand(1);

  RunOptions run;
  std::string preset, config_file;
  run.local_workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  run.worker_binary = DefaultWorkerBinary();
  CLI::App* run_cmd = app.add_subcommand("run", "Run an experiment from a preset or a config file");
  auto* preset_opt = run_cmd->add_option("--preset", preset, "smoke, demo or paper")->check(CLI::IsMember(PresetNames()));
  auto* config_opt = run_cmd->add_option("--config", config_file, "ExperimentConfig in protobuf text format")
                         ->check(CLI::ExistingFile);
  preset_opt->excludes(config_opt);
  run_cmd->add_option("--out", run.out, "Run directory (must not hold a run yet)")->required();
  run_cmd->add_option("--bind", run.bind, "Endpoint workers connect to")->capture_default_str();
  run_cmd->add_option("--local-workers", run.local_workers, "Worker processes to start on this machine")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  run_cmd->add_option("--worker-bin", run.worker_binary, "The evosig-worker binary for local workers")->capture_default_str();
  run_cmd->add_flag("!--no-report", run.report, "Do not write the report at the end");
  run_cmd->add_option("--python", run.python, "Interpreter with matplotlib for the report")->capture_default_str();

  int exit_code = 0;
  run_cmd->callback([&] {
    try {
      if (preset.empty() && config_file.empty()) throw InvalidConfig("give --preset NAME or --config FILE");
      run.config = config_file.empty() ? Preset(preset) : LoadConfigFile(config_file);
      if (config_file.empty()) ValidateConfig(run.config);
      exit_code = RunExperiment(run);
    } catch (const InvalidConfig& e) {
      spdlog::error("{}", e.what());
      exit_code = 2;
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      exit_code = 1;
    }
  });

  std::filesystem::path report_dir;
  std::string python = "/usr/bin/python3";
  CLI::App* report_cmd = app.add_subcommand("report", "Recompute the statistics and write DIR/report/index.html");
  report_cmd->add_option("dir", report_dir, "Run directory")->required()->check(CLI::ExistingDirectory);
  report_cmd->add_option("--python", python, "Interpreter with matplotlib")->capture_default_str();
  report_cmd->callback([&] {
    try {
      exit_code = analysis::RunReport(report_dir, python);
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      exit_code = 1;
    }
  });

  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
