#include "master/jobs/evaluation_task.h"

#include "common/random/rng.h"
#include "common/util/fnv1a.h"

namespace evosig::jobs {

std::uint64_t TaskSeed(std::uint64_t experiment_seed, const std::string& job_key, std::uint64_t batch,
                       std::uint64_t position) {
  return random::DeriveSeed(experiment_seed, util::Fnv1a(job_key), batch, position);
}

v1::EvaluationTask MakeEvaluationTask(TaskSpec spec, const v1::SimulationSettings& settings, std::uint64_t seed) {
  v1::EvaluationTask task;
  *task.mutable_genome() = std::move(spec.genome);
  for (auto leg : spec.removed_legs) task.add_removed_legs(leg);
  task.set_record_joint_targets(spec.record_joint_targets);
  *task.mutable_settings() = settings;
  task.set_seed(seed);
  return task;
}

}  // namespace evosig::jobs
