#include "master/jobs/signature_job.h"

#include <fmt/format.h>

#include <functional>
#include <stdexcept>

#include "common/genome/encoding.h"
#include "common/genome/genome_identity.h"
#include "master/analysis/signature_metrics.h"
#include "master/hexapod/hexapod_objectives.h"
#include "master/hexapod/unchanged_probability.h"
#include "master/jobs/part_file.h"

namespace evosig::jobs {

namespace {
// REDRAW gives up after this many calls: the operator's probabilities are then (near) zero.
constexpr std::uint32_t kMaxRedraws = 1000000;
}  // namespace

SignatureJob::SignatureJob(std::shared_ptr<const config::ExperimentContext> context, v1::Encoding encoding,
                           std::uint32_t replicate, v1::Genome champion, v1::EvaluationResult champion_result,
                           bool done)
    : context_(std::move(context)),
      encoding_(encoding),
      replicate_(replicate),
      champion_(champion),
      parent_(std::move(champion_result)),
      done_(done) {
  const auto& signature = context_->config.signature();
  size_ = static_cast<std::size_t>(signature.intensities_size()) * signature.mutants();
  if (done_) return;  // nothing left to evaluate or write: its mutants are never made
  for (double k : signature.intensities())
    predicted_unchanged_.push_back(hexapod::UnchangedProbability(champion_, context_->variation, k));
  // What each mutant's row records; the genomes themselves are made again by Batch().
  Generate([this](v1::Genome&&, double k, std::uint32_t draws, bool unchanged) {
    intensities_.push_back(k);
    draws_.push_back(draws);
    unchanged_.push_back(unchanged);
  });
}

void SignatureJob::Generate(const std::function<void(v1::Genome&&, double, std::uint32_t, bool)>& each) const {
  // One application of the mutation operator per mutant (protocol §6.3), from the job's own stream.
  random::Rng rng(context_->SeedFor(key()));
  const auto& signature = context_->config.signature();
  const bool redraw = signature.unchanged_mutants() == v1::UNCHANGED_MUTANTS_REDRAW;
  const std::string champion_identity = genome::GenomeIdentity(champion_);
  std::size_t made = 0;
  for (double k : signature.intensities()) {
    for (std::uint32_t m = 0; m < signature.mutants(); ++m, ++made) {
      v1::Genome mutant = champion_;
      hexapod::MutateGenome(mutant, context_->variation, k, rng);
      std::uint32_t draws = 1;
      bool unchanged = genome::GenomeIdentity(mutant) == champion_identity;
      if (redraw && unchanged) {
        // The mutant's own stream: the other mutants, and the job stream, stay as KEEP makes them.
        random::Rng own(context_->SeedFor(fmt::format("{}/redraw/{}", key(), made)));
        while (unchanged) {
          if (draws == kMaxRedraws)
            throw std::runtime_error(fmt::format(
                "{}: signature.unchanged_mutants REDRAW: {} calls of the mutation operator at k = {} all left the "
                "champion unchanged; its mutation probabilities are (close to) zero",
                key(), draws, k));
          mutant = champion_;
          hexapod::MutateGenome(mutant, context_->variation, k, own);
          ++draws;
          unchanged = genome::GenomeIdentity(mutant) == champion_identity;
        }
      }
      each(std::move(mutant), k, draws, unchanged);
    }
  }
}

std::vector<v1::Genome> SignatureJob::Mutants() const {
  std::vector<v1::Genome> mutants;
  mutants.reserve(size_);
  Generate([&](v1::Genome&& mutant, double, std::uint32_t, bool) { mutants.push_back(std::move(mutant)); });
  return mutants;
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
  return fmt::format("signature/{}/{}", genome::EncodingName(encoding_), config::ReplicateLabel(replicate_));
}

std::vector<TaskSpec> SignatureJob::Batch() {
  std::vector<TaskSpec> batch;
  batch.reserve(size_);
  Generate([&](v1::Genome&& mutant, double, std::uint32_t, bool) { batch.push_back({std::move(mutant), {}}); });
  return batch;
}

void SignatureJob::Complete(std::vector<v1::EvaluationResult> results) {
  PartFile rows(context_->parts_dir / fmt::format("signature_{}_{}.csv", genome::EncodingName(encoding_),
                                                  config::ReplicateLabel(replicate_)));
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
  // Nothing more reads them: a finished job is only saved (by its champion) until the run ends.
  std::vector<double>().swap(intensities_);
  std::vector<std::uint32_t>().swap(draws_);
  std::vector<bool>().swap(unchanged_);
}

std::string SignatureJob::Row(std::size_t i, std::uint32_t index, const v1::EvaluationResult& r) const {
  const double parent = parent_.forward_displacement();
  const std::size_t entries = static_cast<std::size_t>(parent_.contact_rows()) * parent_.contact_legs();
  const bool dead = !hexapod::IsAlive(r);
  // A dead mutant performs like the original code's dead individuals: lethal (f1 far below -1).
  const double performance = dead ? context_->config.objectives().dead_value() : r.forward_displacement();
  const std::size_t intensity = i / context_->config.signature().mutants();
  return fmt::format(
      "{},{},{},{},{},{},{},{},{},{},{},{},{},{}", genome::EncodingName(encoding_), replicate_, intensities_[i], index,
      parent, r.forward_displacement(), analysis::PerformanceChange(parent, performance),
      analysis::GaitDiversity(parent_.contacts(), r.contacts(), entries), dead ? 1 : 0, ToHex(parent_.contacts()),
      ToHex(r.contacts()), unchanged_[i] ? 1 : 0, draws_[i], predicted_unchanged_[intensity]);
}

}  // namespace evosig::jobs
