// `evosig-master run` and `resume`: prepare (or reopen) the run directory, start the broker and
// local workers, run every stage of every (encoding, replicate) concurrently with checkpoints,
// and write the result tables and the report.
#pragma once

#include <filesystem>
#include <string>

#include "master/cluster/broker_settings.h"
#include "master/report/report_script.h"
#include "proto/experiment.pb.h"

namespace evosig::run {

struct ServeOptions {
  std::filesystem::path out;  // the run directory
  std::string bind = cluster::kLoopbackEphemeralBind;
  int local_workers = 0;
  std::string worker_binary;
  bool curve = false;     // CURVE encryption + authorized worker keys (DIR/keys)
  bool insecure = false;  // allow a non-loopback bind without CURVE
  bool report = true;     // write the report at the end
  std::string python = report::kDefaultPython;
};

// Exit codes: 0 finished, or stopped by a signal after a checkpoint (resumable); 1 failure;
// 2 bad usage or input (config, run directory, checkpoint).
int RunExperiment(const v1::ExperimentConfig& config, const ServeOptions& options);
// `config_file` empty: the checkpoint's config. Otherwise it must differ only in what is safe to
// change on resume (see ResumeConfigChanges in config_changes.h).
int ResumeExperiment(const ServeOptions& options, const std::string& config_file);

}  // namespace evosig::run
