#include "master/jobs/nsga2_job.h"

#include "master/jobs/nsga2_state_message.h"

namespace evosig::jobs {

Nsga2Job::Nsga2Job(std::shared_ptr<const config::ExperimentContext> context, v1::Encoding encoding,
                   std::uint32_t replicate, HexapodNsga2 algorithm, std::vector<std::uint32_t> removed_legs,
                   std::uint64_t generations, std::filesystem::path rows, Nsga2JobProgress progress,
                   std::uint64_t saved_rows_bytes)
    : context_(std::move(context)),
      encoding_(encoding),
      replicate_(replicate),
      ea_(std::move(algorithm)),
      removed_legs_(std::move(removed_legs)),
      generations_(generations),
      progress_(progress),
      rows_(std::move(rows)) {
  rows_.TruncateTo(saved_rows_bytes);
}

std::vector<TaskSpec> Nsga2Job::Batch() {
  std::vector<TaskSpec> batch;
  for (const auto& genome : ea_.Ask()) batch.push_back({genome, removed_legs_});
  return batch;
}

void Nsga2Job::Complete(std::vector<v1::EvaluationResult> results) {
  progress_.evaluations += results.size();
  ea_.Tell(std::move(results));
  progress_.told_initial = true;
  RecordGeneration();
}

std::vector<KnownResult> Nsga2Job::KnownResults() const {
  std::vector<KnownResult> known;
  for (const auto& parent : ea_.population()) known.push_back({&parent.genome, removed_legs_, false, &parent.outcome});
  return known;
}

HexapodNsga2 Nsga2Job::MakeAlgorithm(const config::ExperimentContext& context, v1::Encoding encoding,
                                     std::uint64_t seed, std::vector<v1::Genome> initial) {
  return HexapodNsga2(moea::Nsga2Settings{context.config.evolution().population_size()},
                      std::make_shared<hexapod::GenomeVariation>(encoding, context.variation, 1.0), context.objectives,
                      random::Rng(seed), std::move(initial));
}

HexapodNsga2 Nsga2Job::RestoreAlgorithm(const config::ExperimentContext& context, v1::Encoding encoding,
                                        const v1::Nsga2StateMessage& saved) {
  return HexapodNsga2::Restore(moea::Nsga2Settings{context.config.evolution().population_size()},
                               std::make_shared<hexapod::GenomeVariation>(encoding, context.variation, 1.0),
                               context.objectives, Nsga2StateFromMessage(saved));
}

template <typename M>
void Nsga2Job::SaveAlgorithm(M& message) const {
  *message.mutable_algorithm() = Nsga2StateToMessage(ea_.State());
  message.set_told_initial(progress_.told_initial);
  message.set_evaluations(progress_.evaluations);
}

template void Nsga2Job::SaveAlgorithm(v1::EvolutionJobState&) const;
template void Nsga2Job::SaveAlgorithm(v1::RecoveryJobState&) const;

}  // namespace evosig::jobs
