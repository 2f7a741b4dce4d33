// Takes the master's checkpoints: at least every interval_seconds and after every interval_batches
// completed generations, on a stop signal, and at the end. A checkpoint is taken between scheduler
// turns, so every job is at a batch boundary plus the results of its current batch already in.
#pragma once

#include <chrono>
#include <filesystem>

#include "master/scheduling/scheduler.h"
#include "proto/checkpoint.pb.h"

namespace evosig::run {

class Checkpointer {
 public:
  // `previous`: the checkpoint resumed from, or nullptr for a fresh run.
  Checkpointer(std::filesystem::path run_dir, const v1::ExperimentConfig& config, const v1::Checkpoint* previous);

  void MaybeWrite(scheduling::Scheduler& scheduler, const scheduling::SchedulerProgress& progress);
  void Write(scheduling::Scheduler& scheduler, const scheduling::SchedulerProgress& progress);
  double elapsed_seconds() const;
  std::uint64_t last_bytes() const { return last_bytes_; }  // of the newest checkpoint written
  // The last checkpoint this session wrote: its sequence number and when (none_written before the first).
  bool none_written() const { return !written_; }
  std::uint64_t last_sequence() const { return sequence_ - 1; }
  std::chrono::system_clock::time_point last_written() const { return last_wall_; }

 private:
  std::filesystem::path dir_;
  const v1::ExperimentConfig& config_;
  std::uint64_t sequence_ = 0;
  double elapsed_before_ = 0;
  std::uint64_t batches_at_last_ = 0;
  std::uint64_t last_bytes_ = 0;
  std::chrono::steady_clock::time_point started_, last_;
  std::chrono::system_clock::time_point last_wall_;
  bool written_ = false;
};

}  // namespace evosig::run
