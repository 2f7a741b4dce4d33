#include "experiment/recovery_job.h"

#include <cmath>

#include <fmt/format.h>

#include "analysis/recovery_metrics.h"
#include "genome/encoding.h"

namespace evosig {


std::vector<v1::Genome> RecoveryJob::InitialMutants(const ExperimentContext& context, const std::string& key,
                                                    const v1::Genome& champion) {
  Rng rng(context.SeedFor(key + "/initial"));
  std::vector<v1::Genome> mutants;
  for (std::uint32_t i = 0; i < context.config.evolution().population_size(); ++i) {
    v1::Genome m = champion;
    evolution::MutateGenome(m, context.variation, context.config.recovery().intensity(), rng);
    mutants.push_back(std::move(m));
  }
  return mutants;
}

RecoveryJob::RecoveryJob(std::shared_ptr<const ExperimentContext> context, v1::Encoding encoding,
                         std::uint32_t replicate, int scenario, const v1::Genome& champion, double intact_displacement)
    : context_(std::move(context)),
      encoding_(encoding),
      replicate_(replicate),
      scenario_(scenario),
      removed_legs_(context_->config.recovery().scenarios(scenario).removed_legs().begin(),
                    context_->config.recovery().scenarios(scenario).removed_legs().end()),
      intact_displacement_(intact_displacement),
      ea_(evolution::Nsga2Settings{context_->config.evolution().population_size()},
          std::make_shared<evolution::GenomeVariation>(encoding, context_->variation, 1.0), context_->objectives,
          Rng(context_->SeedFor(key())), InitialMutants(*context_, key(), champion)),
      rows_(context_->parts_dir / fmt::format("recovery_{}.csv", Label())) {}

std::string RecoveryJob::Label() const {
  return fmt::format("{}_{}_s{}", EncodingName(encoding_), ReplicateLabel(replicate_), scenario_ + 1);
}

std::string RecoveryJob::key() const {
  return fmt::format("recovery/{}/{}/s{}", EncodingName(encoding_), ReplicateLabel(replicate_), scenario_ + 1);
}

bool RecoveryJob::Finished() const {
  return told_initial_ && ea_.generation() >= context_->config.recovery().generations();
}

std::vector<TaskSpec> RecoveryJob::Batch() {
  std::vector<TaskSpec> batch;
  for (const auto& genome : ea_.Ask()) batch.push_back({genome, removed_legs_});
  return batch;
}

std::uint64_t RecoveryJob::batch_number() const { return told_initial_ ? ea_.generation() + 1 : 0; }

void RecoveryJob::Complete(std::vector<v1::EvaluationResult> results) {
  evaluations_ += results.size();
  ea_.Tell(std::move(results));
  told_initial_ = true;
  // Best forward displacement among the living whose trajectory stays within the champion rule's
  // angle; 0 when none does.
  double best = 0;
  for (const auto& individual : ea_.population()) {
    const auto& r = individual.outcome;
    if (evolution::IsAlive(r) && std::abs(r.angle_degrees()) <= context_->champion.max_angle_degrees)
      best = std::max(best, r.forward_displacement());
  }
  // A champion that did not walk forward leaves nothing to recover: proportion 0.
  const double proportion = intact_displacement_ > 0 ? best / intact_displacement_ : 0.0;
  proportions_.push_back({static_cast<int>(ea_.generation()), proportion});
  rows_.AppendLine(fmt::format("{},{},{},{},{},{}", EncodingName(encoding_), replicate_, scenario_ + 1,
                               ea_.generation(), best, proportion));
  if (Finished()) {
    rows_.Sync();
    PartFile summary(context_->parts_dir / fmt::format("recovery_summary_{}.csv", Label()));
    summary.TruncateTo(0);
    const auto& recovery = context_->config.recovery();
    summary.AppendLine(fmt::format("{},{},{},{},{}", EncodingName(encoding_), replicate_, scenario_ + 1,
                                   analysis::GenerationsToThreshold(proportions_, recovery.threshold(),
                                                                    static_cast<int>(recovery.generations())),
                                   analysis::FinalProportion(proportions_)));
    summary.Sync();
  }
}

}  // namespace evosig
