// Stage 4 (protocol §6.4): for one damage scenario, a population of mutants of the champion evolves on
// the damaged robot. Each generation records the best displacement with |δ| within the champion
// rule's angle over the champion's intact displacement; at the end, the generations to reach the
// threshold (G_d when never) and the final proportion.
#pragma once

#include "master/analysis/recovery_metrics.h"
#include "master/jobs/nsga2_job.h"

namespace evosig::jobs {

// The recovery.csv row of a generation (scenario 0-based) whose best displacement is `best`.
std::string RecoveryRow(v1::Encoding encoding, std::uint32_t replicate, int scenario, std::uint64_t generation,
                        double best, double intact_displacement);

class RecoveryJob : public Nsga2Job {
 public:
  // `scenario` indexes config.recovery.scenarios; it is written 1-based as in the paper.
  RecoveryJob(std::shared_ptr<const config::ExperimentContext> context, v1::Encoding encoding, std::uint32_t replicate,
              int scenario, const v1::Genome& champion, double intact_displacement);
  // The job as a checkpoint recorded it.
  RecoveryJob(std::shared_ptr<const config::ExperimentContext> context, const v1::JobState& saved);

  std::string key() const override;
  Stage stage() const override { return Stage::kRecovery; }
  void Save(v1::JobState& state) override;

 private:
  void RecordGeneration() override;

  int scenario_;
  double intact_displacement_;
  std::vector<analysis::RecoveryPoint> proportions_;  // per generation, for the summary
};

}  // namespace evosig::jobs
