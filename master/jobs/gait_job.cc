#include "master/jobs/gait_job.h"

#include <fmt/format.h>

#include <algorithm>

#include "common/genome/encoding.h"
#include "master/analysis/gait_frequency.h"
#include "master/jobs/part_file.h"

namespace evosig::jobs {

namespace {
constexpr int kServos = 18;
}

ServoFrequencies ComputeServoFrequencies(const v1::EvaluationResult& result, const v1::SimulationSettings& settings) {
  ServoFrequencies f;
  const int calls = result.joint_targets_size() / kServos;
  const int warmup = settings.controller_warmup_call() ? 1 : 0;
  const int rows = calls - warmup;  // control steps
  if (rows <= 0) return f;
  const double dt = settings.control_step();
  const double seconds = std::min(rows * dt, settings.duration());
  std::vector<double> calls_signal(calls);
  double count_sum = 0, dft_sum = 0;
  for (int servo = 0; servo < kServos; ++servo) {
    for (int c = 0; c < calls; ++c) calls_signal[c] = result.joint_targets(c * kServos + servo);
    // The count runs over every call, as the authors' signal; the DFT over the control steps.
    const double count = analysis::DescendingOnsets(calls_signal) / seconds;
    count_sum += count;
    if (servo % 3 != 2) f.count_max = std::max(f.count_max, count);
    dft_sum += analysis::DominantFrequency(std::span<const double>(calls_signal).subspan(warmup), dt);
  }
  f.count_mean = count_sum / kServos;
  f.dft_mean = dft_sum / kServos;
  return f;
}

GaitJob::GaitJob(std::shared_ptr<const config::ExperimentContext> context, v1::Encoding encoding,
                 std::uint32_t replicate, v1::Genome champion, bool done)
    : context_(std::move(context)),
      encoding_(encoding),
      replicate_(replicate),
      champion_(std::move(champion)),
      done_(done) {}

std::string GaitJob::key() const {
  return fmt::format("gait/{}/{}", genome::EncodingName(encoding_), config::ReplicateLabel(replicate_));
}

void GaitJob::Complete(std::vector<v1::EvaluationResult> results) {
  PartFile row(context_->parts_dir /
               fmt::format("gait_{}_{}.csv", genome::EncodingName(encoding_), config::ReplicateLabel(replicate_)));
  row.TruncateTo(0);
  // A dead or failed re-evaluation has no signal worth a frequency: 0 (the same champion passed before).
  const ServoFrequencies f = ComputeServoFrequencies(results.at(0), context_->config.simulation());
  row.AppendLine(fmt::format("{},{},{},{},{}", genome::EncodingName(encoding_), replicate_, f.count_mean, f.count_max,
                             f.dft_mean));
  row.Sync();
  done_ = true;
}

void GaitJob::Save(v1::JobState& state) {
  state.set_encoding(encoding_);
  state.set_replicate(replicate_);
  *state.mutable_gait()->mutable_champion() = champion_;
  state.mutable_gait()->set_done(done_);
}

}  // namespace evosig::jobs
