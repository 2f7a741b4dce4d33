// `evosig-master run`: prepares the run directory, starts the broker (and local workers), runs
// every stage of every (encoding, replicate) concurrently, and writes the result tables.
#pragma once

#include <filesystem>
#include <string>

#include "proto/experiment.pb.h"

namespace evosig {

struct RunOptions {
  v1::ExperimentConfig config;          // complete and validated
  std::filesystem::path out;            // the run directory
  std::string bind = "tcp://127.0.0.1:0";
  int local_workers = 0;
  std::string worker_binary;
  bool report = true;                   // write the report at the end
  std::string python = "/usr/bin/python3";
};

// Exit codes: 0 finished or stopped by a signal (resumable), 1 failure, 2 bad usage/input.
int RunExperiment(const RunOptions& options);

}  // namespace evosig
