#include "experiment/gait_job.h"

#include <fmt/format.h>

#include "analysis/gait_frequency.h"
#include "experiment/part_file.h"
#include "genome/encoding.h"

namespace evosig {

namespace {
constexpr int kServos = 18;
}

double MeanServoFrequency(const v1::EvaluationResult& result, double control_step) {
  const int rows = result.joint_targets_size() / kServos;
  if (rows == 0) return 0;
  double sum = 0;
  std::vector<double> signal(rows);
  for (int servo = 0; servo < kServos; ++servo) {
    for (int t = 0; t < rows; ++t) signal[t] = result.joint_targets(t * kServos + servo);
    sum += analysis::DominantFrequency(signal, control_step);
  }
  return sum / kServos;
}

GaitJob::GaitJob(std::shared_ptr<const ExperimentContext> context, v1::Encoding encoding, std::uint32_t replicate,
                 v1::Genome champion, bool done)
    : context_(std::move(context)), encoding_(encoding), replicate_(replicate), champion_(std::move(champion)), done_(done) {}

std::string GaitJob::key() const { return fmt::format("gait/{}/{}", EncodingName(encoding_), ReplicateLabel(replicate_)); }

void GaitJob::Complete(std::vector<v1::EvaluationResult> results) {
  PartFile row(context_->parts_dir / fmt::format("gait_{}_{}.csv", EncodingName(encoding_), ReplicateLabel(replicate_)));
  row.TruncateTo(0);
  // A dead or failed re-evaluation has no signal worth a frequency: 0 (the same champion passed before).
  row.AppendLine(fmt::format("{},{},{}", EncodingName(encoding_), replicate_,
                             MeanServoFrequency(results.at(0), context_->config.simulation().control_step())));
  row.Sync();
  done_ = true;
}

void GaitJob::Save(v1::JobState& state) {
  state.set_encoding(encoding_);
  state.set_replicate(replicate_);
  *state.mutable_gait()->mutable_champion() = champion_;
  state.mutable_gait()->set_done(done_);
}

}  // namespace evosig
