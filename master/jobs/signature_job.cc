#include "master/jobs/signature_job.h"

#include <fmt/format.h>

#include "common/genome/encoding.h"
#include "master/analysis/signature_metrics.h"
#include "master/hexapod/hexapod_objectives.h"
#include "master/jobs/part_file.h"

namespace evosig {

SignatureJob::SignatureJob(std::shared_ptr<const ExperimentContext> context, v1::Encoding encoding,
                           std::uint32_t replicate, v1::Genome champion, v1::EvaluationResult champion_result,
                           bool done)
    : context_(std::move(context)),
      encoding_(encoding),
      replicate_(replicate),
      champion_(champion),
      parent_(std::move(champion_result)),
      done_(done) {
  // One application of the mutation operator per mutant (protocol §6.3), from the job's own stream.
  Rng rng(context_->SeedFor(key()));
  const auto& signature = context_->config.signature();
  for (double k : signature.intensities())
    for (std::uint32_t m = 0; m < signature.mutants(); ++m) {
      v1::Genome mutant = champion;
      evolution::MutateGenome(mutant, context_->variation, k, rng);
      mutants_.push_back(std::move(mutant));
      intensities_.push_back(k);
    }
}

void SignatureJob::Save(v1::JobState& state) {
  state.set_encoding(encoding_);
  state.set_replicate(replicate_);
  auto* s = state.mutable_signature();
  *s->mutable_champion() = champion_;
  *s->mutable_champion_result() = parent_;
  s->set_done(done_);
}

std::string SignatureJob::key() const {
  return fmt::format("signature/{}/{}", EncodingName(encoding_), ReplicateLabel(replicate_));
}

std::vector<TaskSpec> SignatureJob::Batch() {
  std::vector<TaskSpec> batch;
  for (const auto& m : mutants_) batch.push_back({m, {}});
  return batch;
}

void SignatureJob::Complete(std::vector<v1::EvaluationResult> results) {
  PartFile rows(context_->parts_dir /
                fmt::format("signature_{}_{}.csv", EncodingName(encoding_), ReplicateLabel(replicate_)));
  rows.TruncateTo(0);
  std::uint32_t index = 0;
  double previous_k = intensities_.empty() ? 0 : intensities_[0];
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (intensities_[i] != previous_k) index = 0;
    previous_k = intensities_[i];
    rows.AppendLine(Row(i, index++, results[i]));
  }
  rows.Sync();
  done_ = true;
}

std::string SignatureJob::Row(std::size_t i, std::uint32_t index, const v1::EvaluationResult& r) const {
  const double parent = parent_.forward_displacement();
  const std::size_t entries = static_cast<std::size_t>(parent_.contact_rows()) * parent_.contact_legs();
  const bool dead = !evolution::IsAlive(r);
  // A dead mutant performs like the original code's dead individuals: lethal (f1 far below -1).
  const double performance = dead ? context_->config.objectives().dead_value() : r.forward_displacement();
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{}", EncodingName(encoding_), replicate_, intensities_[i], index,
                     parent, r.forward_displacement(), analysis::PerformanceChange(parent, performance),
                     analysis::GaitDiversity(parent_.contacts(), r.contacts(), entries), dead ? 1 : 0,
                     ToHex(parent_.contacts()), ToHex(r.contacts()));
}

}  // namespace evosig
