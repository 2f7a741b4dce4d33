// Stage 1 (protocol §6.1): NSGA-II on the intact robot for one encoding and replicate. Each
// generation appends a row to the evolution table; at the end the champion (protocol §6.2) is written
// and its signature and recovery jobs follow.
#pragma once

#include "master/jobs/nsga2_job.h"

namespace evosig::jobs {

// The champions.csv row of a champion (its outcome and genome).
std::string ChampionRow(v1::Encoding encoding, std::uint32_t replicate, const v1::EvaluationResult& champion,
                        const v1::Genome& genome);

class EvolutionJob : public Nsga2Job {
 public:
  // A fresh run, or (saved != nullptr) the run as a checkpoint recorded it.
  EvolutionJob(std::shared_ptr<const config::ExperimentContext> context, v1::Encoding encoding, std::uint32_t replicate,
               const v1::JobState* saved = nullptr);

  std::string key() const override;
  Stage stage() const override { return Stage::kEvolution; }
  std::vector<std::unique_ptr<Job>> FollowUps() override;
  void Save(v1::JobState& state) override;

 private:
  void RecordGeneration() override;
};

}  // namespace evosig::jobs
