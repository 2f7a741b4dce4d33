#include "experiment/recovery_job.h"

#include <cmath>

#include <fmt/format.h>

#include "analysis/recovery_metrics.h"
#include "experiment/algorithm_state.h"
#include "experiment/part_marks.h"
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

namespace {
std::vector<std::uint32_t> ScenarioLegs(const ExperimentContext& context, int scenario) {
  const auto& legs = context.config.recovery().scenarios(scenario).removed_legs();
  return {legs.begin(), legs.end()};
}
}  // namespace

RecoveryJob::RecoveryJob(std::shared_ptr<const ExperimentContext> context, v1::Encoding encoding,
                         std::uint32_t replicate, int scenario, const v1::Genome& champion, double intact_displacement)
    : context_(std::move(context)),
      encoding_(encoding),
      replicate_(replicate),
      scenario_(scenario),
      removed_legs_(ScenarioLegs(*context_, scenario)),
      intact_displacement_(intact_displacement),
      ea_(evolution::Nsga2Settings{context_->config.evolution().population_size()},
          std::make_shared<evolution::GenomeVariation>(encoding, context_->variation, 1.0), context_->objectives,
          Rng(context_->SeedFor(KeyOf(encoding, replicate, scenario))),
          InitialMutants(*context_, KeyOf(encoding, replicate, scenario), champion)),
      rows_(context_->parts_dir / fmt::format("recovery_{}.csv", LabelOf(encoding, replicate, scenario))) {
  rows_.TruncateTo(0);  // rows of an earlier attempt after the last checkpoint are redone
}

RecoveryJob::RecoveryJob(std::shared_ptr<const ExperimentContext> context, const v1::JobState& saved)
    : context_(std::move(context)),
      encoding_(saved.encoding()),
      replicate_(saved.replicate()),
      scenario_(static_cast<int>(saved.recovery().scenario())),
      removed_legs_(ScenarioLegs(*context_, scenario_)),
      intact_displacement_(saved.recovery().intact_displacement()),
      ea_(HexapodNsga2::Restore(evolution::Nsga2Settings{context_->config.evolution().population_size()},
                                std::make_shared<evolution::GenomeVariation>(encoding_, context_->variation, 1.0),
                                context_->objectives, FromMessage(saved.recovery().algorithm()))),
      told_initial_(saved.recovery().told_initial()),
      evaluations_(saved.recovery().evaluations()),
      rows_(context_->parts_dir / fmt::format("recovery_{}.csv", LabelOf(encoding_, replicate_, scenario_))) {
  for (int g = 0; g < saved.recovery().proportions_size(); ++g) proportions_.push_back({g, saved.recovery().proportions(g)});
  rows_.TruncateTo(MarkedBytes(saved, rows_));
}

void RecoveryJob::Save(v1::JobState& state) {
  state.set_encoding(encoding_);
  state.set_replicate(replicate_);
  auto* r = state.mutable_recovery();
  *r->mutable_algorithm() = ToMessage(ea_.State());
  r->set_told_initial(told_initial_);
  r->set_evaluations(evaluations_);
  for (const auto& point : proportions_) r->add_proportions(point.proportion);
  r->set_scenario(static_cast<std::uint32_t>(scenario_));
  r->set_intact_displacement(intact_displacement_);
  Mark(state, rows_);
}

std::string RecoveryJob::LabelOf(v1::Encoding encoding, std::uint32_t replicate, int scenario) {
  return fmt::format("{}_{}_s{}", EncodingName(encoding), ReplicateLabel(replicate), scenario + 1);
}

std::string RecoveryJob::KeyOf(v1::Encoding encoding, std::uint32_t replicate, int scenario) {
  return fmt::format("recovery/{}/{}/s{}", EncodingName(encoding), ReplicateLabel(replicate), scenario + 1);
}

std::string RecoveryJob::Label() const { return LabelOf(encoding_, replicate_, scenario_); }

std::string RecoveryJob::key() const { return KeyOf(encoding_, replicate_, scenario_); }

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
