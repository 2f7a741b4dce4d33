#include "experiment/evolution_job.h"

#include <fmt/format.h>

#include "experiment/algorithm_state.h"
#include "experiment/part_marks.h"
#include "experiment/recovery_job.h"
#include "experiment/signature_job.h"
#include "genome/encoding.h"
#include "util/proto_io.h"

namespace evosig {

namespace {
std::vector<const v1::EvaluationResult*> Outcomes(const HexapodNsga2& ea) {
  std::vector<const v1::EvaluationResult*> out;
  for (const auto& individual : ea.population()) out.push_back(&individual.outcome);
  return out;
}
}  // namespace

HexapodNsga2 EvolutionJob::MakeAlgorithm(const ExperimentContext& context, v1::Encoding encoding,
                                         const std::string& key, const v1::JobState* saved) {
  const evolution::Nsga2Settings settings{context.config.evolution().population_size()};
  auto variation = std::make_shared<evolution::GenomeVariation>(encoding, context.variation, 1.0);
  if (saved) return HexapodNsga2::Restore(settings, variation, context.objectives, FromMessage(saved->evolution().algorithm()));
  return HexapodNsga2(settings, variation, context.objectives, Rng(context.SeedFor(key)));
}

EvolutionJob::EvolutionJob(std::shared_ptr<const ExperimentContext> context, v1::Encoding encoding,
                           std::uint32_t replicate, const v1::JobState* saved)
    : context_(std::move(context)),
      encoding_(encoding),
      replicate_(replicate),
      ea_(MakeAlgorithm(*context_, encoding, fmt::format("evolution/{}/{}", EncodingName(encoding), ReplicateLabel(replicate)),
                        saved)),
      rows_(context_->parts_dir / fmt::format("evolution_{}_{}.csv", EncodingName(encoding), ReplicateLabel(replicate))) {
  if (saved) {
    told_initial_ = saved->evolution().told_initial();
    evaluations_ = saved->evolution().evaluations();
  }
  // Rows written after the checkpoint (or by an earlier attempt) are dropped: they will be redone.
  rows_.TruncateTo(saved ? MarkedBytes(*saved, rows_) : 0);
}

void EvolutionJob::Save(v1::JobState& state) {
  state.set_encoding(encoding_);
  state.set_replicate(replicate_);
  auto* e = state.mutable_evolution();
  *e->mutable_algorithm() = ToMessage(ea_.State());
  e->set_told_initial(told_initial_);
  e->set_evaluations(evaluations_);
  Mark(state, rows_);
}

std::string EvolutionJob::key() const {
  return fmt::format("evolution/{}/{}", EncodingName(encoding_), ReplicateLabel(replicate_));
}

bool EvolutionJob::Finished() const {
  return told_initial_ && ea_.generation() >= context_->config.evolution().generations();
}

std::vector<TaskSpec> EvolutionJob::Batch() {
  std::vector<TaskSpec> batch;
  for (const auto& genome : ea_.Ask()) batch.push_back({genome, {}});
  return batch;
}

std::uint64_t EvolutionJob::batch_number() const { return told_initial_ ? ea_.generation() + 1 : 0; }

void EvolutionJob::Complete(std::vector<v1::EvaluationResult> results) {
  evaluations_ += results.size();
  ea_.Tell(std::move(results));
  told_initial_ = true;
  RecordGeneration();
}

void EvolutionJob::RecordGeneration() {
  const auto outcomes = Outcomes(ea_);
  const auto champion = evolution::SelectChampion(outcomes, context_->champion);
  const auto& best = ea_.population()[champion.index].outcome;
  double best_obj0 = -1e300, obj2_sum = 0;
  int living = 0;
  for (const auto& individual : ea_.population()) {
    best_obj0 = std::max(best_obj0, individual.objectives[0]);
    if (evolution::IsAlive(individual.outcome)) {
      obj2_sum += individual.objectives[2];
      ++living;
    }
  }
  // mean_obj2 averages the living (the dead carry the dead value, not a diversity).
  rows_.AppendLine(fmt::format("{},{},{},{},{},{},{},{}", EncodingName(encoding_), replicate_, ea_.generation(),
                               best.forward_displacement(), best.angle_degrees(), best_obj0,
                               living ? obj2_sum / living : 0.0, evaluations_));
}

std::vector<std::unique_ptr<Job>> EvolutionJob::FollowUps() {
  const auto outcomes = Outcomes(ea_);
  const auto champion = evolution::SelectChampion(outcomes, context_->champion);
  const auto& individual = ea_.population()[champion.index];
  const std::string label = fmt::format("{}_{}", EncodingName(encoding_), ReplicateLabel(replicate_));
  std::filesystem::create_directories(context_->results_dir / "champions");
  WriteJsonFile((context_->results_dir / "champions" / (label + ".genome.json")).string(), individual.genome);
  WriteJsonFile((context_->results_dir / "champions" / (label + ".result.json")).string(), individual.outcome);
  PartFile row(context_->parts_dir / fmt::format("champion_{}.csv", label));
  row.TruncateTo(0);
  row.AppendLine(fmt::format("{},{},{},{},{}", EncodingName(encoding_), replicate_,
                             individual.outcome.forward_displacement(), individual.outcome.angle_degrees(),
                             ToHex(individual.outcome.contacts())));
  row.Sync();
  rows_.Sync();

  std::vector<std::unique_ptr<Job>> next;
  const auto& config = context_->config;
  if (config.signature().enabled())
    next.push_back(std::make_unique<SignatureJob>(context_, encoding_, replicate_, individual.genome, individual.outcome));
  if (config.recovery().enabled())
    for (int s = 0; s < config.recovery().scenarios_size(); ++s)
      next.push_back(std::make_unique<RecoveryJob>(context_, encoding_, replicate_, s, individual.genome,
                                                   individual.outcome.forward_displacement()));
  return next;
}

}  // namespace evosig
