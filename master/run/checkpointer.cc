#include "master/run/checkpointer.h"

#include <spdlog/spdlog.h>

#include <cstdlib>
#include <fstream>
#include <thread>

#include "common/transport/protocol.h"
#include "master/checkpoint/checkpoint_file.h"

namespace evosig::run {

namespace {
// Test hook: EVOSIG_TEST_CHECKPOINT_PAUSE=<seconds> pauses between the durable write of a
// checkpoint's temporary file and its rename, after creating checkpoint/paused, so a test can
// kill the master in the middle of a checkpoint.
std::function<void()> PauseHook(const std::filesystem::path& dir) {
  const char* pause = std::getenv("EVOSIG_TEST_CHECKPOINT_PAUSE");
  if (!pause) return {};
  const double seconds = std::atof(pause);
  return [dir, seconds] {
    std::ofstream(dir / "paused") << "paused\n";
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  };
}
}  // namespace

Checkpointer::Checkpointer(std::filesystem::path run_dir, const v1::ExperimentConfig& config,
                           const v1::Checkpoint* previous)
    : dir_(std::move(run_dir) / "checkpoint"), config_(config) {
  if (previous) {
    sequence_ = previous->sequence() + 1;
    elapsed_before_ = previous->elapsed_seconds();
  }
  started_ = last_ = std::chrono::steady_clock::now();
}

double Checkpointer::elapsed_seconds() const {
  return elapsed_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

void Checkpointer::MaybeWrite(scheduling::Scheduler& scheduler, const scheduling::SchedulerProgress& progress) {
  const auto& c = config_.checkpoint();
  const bool by_time = std::chrono::steady_clock::now() - last_ >= std::chrono::duration<double>(c.interval_seconds());
  const bool by_batches = c.interval_batches() > 0 && progress.batches_done - batches_at_last_ >= c.interval_batches();
  if (by_time || by_batches) Write(scheduler, progress);
}

void Checkpointer::Write(scheduling::Scheduler& scheduler, const scheduling::SchedulerProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  v1::Checkpoint checkpoint;
  checkpoint.set_format_version(checkpoint::kCheckpointFormatVersion);
  checkpoint.set_build_id(transport::BuildId());
  checkpoint.set_sequence(sequence_++);
  *checkpoint.mutable_config() = config_;
  for (auto& state : scheduler.Snapshot()) *checkpoint.add_jobs() = std::move(state);
  checkpoint.set_evaluations_done(progress.evaluations_done);
  checkpoint.set_evaluations_failed(progress.evaluations_failed);
  checkpoint.set_evaluations_reused(progress.evaluations_reused);
  accounting::SaveTallies(progress.tallies, checkpoint.mutable_tallies());
  checkpoint.set_elapsed_seconds(elapsed_seconds());
  const auto path = checkpoint::WriteCheckpoint(dir_, checkpoint, config_.checkpoint().keep(), PauseHook(dir_));
  last_ = std::chrono::steady_clock::now();
  last_bytes_ = std::filesystem::file_size(path);
  last_wall_ = std::chrono::system_clock::now();
  written_ = true;
  batches_at_last_ = progress.batches_done;
  // Worth a line when it is slow enough to matter (a paper-width run); smoke runs write one a second.
  const double seconds = std::chrono::duration<double>(last_ - t0).count();
  spdlog::log(seconds >= 0.05 ? spdlog::level::info : spdlog::level::debug,
              "checkpoint {} ({} bytes) written durably in {:.3f} s", path.filename().string(), last_bytes_, seconds);
}

}  // namespace evosig::run
