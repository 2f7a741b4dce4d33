#include "master/accounting/planned_tasks.h"

namespace evosig::accounting {

EvaluationTallies PlannedTasks(const v1::ExperimentConfig& config) {
  const std::uint64_t p = config.evolution().population_size();
  const std::uint64_t replicates = config.replicates();
  EvaluationTallies planned;
  for (int e : config.encodings()) {
    const auto encoding = static_cast<v1::Encoding>(e);
    // The initial population and one batch of children per generation.
    planned[{jobs::Stage::kEvolution, encoding}].tasks = replicates * p * (config.evolution().generations() + 1ULL);
    planned[{jobs::Stage::kGait, encoding}].tasks = replicates;  // the champion again, recording its joint targets
    if (config.signature().enabled())
      planned[{jobs::Stage::kSignature, encoding}].tasks =
          replicates * config.signature().mutants() * static_cast<std::uint64_t>(config.signature().intensities_size());
    if (config.recovery().enabled())
      planned[{jobs::Stage::kRecovery, encoding}].tasks =
          replicates * static_cast<std::uint64_t>(config.recovery().scenarios_size()) * p *
          (config.recovery().generations() + 1ULL);
  }
  return planned;
}

std::uint64_t PlannedEvaluations(const v1::ExperimentConfig& config) {
  std::uint64_t total = 0;
  for (const auto& [key, tally] : PlannedTasks(config)) total += tally.tasks;
  return total;
}

}  // namespace evosig::accounting
