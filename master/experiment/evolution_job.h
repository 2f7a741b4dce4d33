// Stage 1 (SPEC §6.1): NSGA-II on the intact robot for one encoding and replicate. Each
// generation appends a row to the evolution table; at the end the champion (SPEC §6.2) is written
// and its signature and recovery jobs follow.
#pragma once

#include <memory>

#include "evolution/nsga2.h"
#include "experiment/context.h"
#include "experiment/job.h"
#include "experiment/part_file.h"

namespace evosig {

using HexapodNsga2 = evolution::Nsga2<v1::Genome, v1::EvaluationResult>;

// The row format of results/evolution.csv.
inline constexpr const char* kEvolutionHeader =
    "encoding,replicate,generation,champion_displacement,champion_angle,best_obj0,mean_obj2,evaluations";
inline constexpr const char* kChampionsHeader = "encoding,replicate,displacement,angle,gait";

class EvolutionJob : public Job {
 public:
  // A fresh run, or (saved != nullptr) the run as a checkpoint recorded it.
  EvolutionJob(std::shared_ptr<const ExperimentContext> context, v1::Encoding encoding, std::uint32_t replicate,
               const v1::JobState* saved = nullptr);

  std::string key() const override;
  std::string stage() const override { return "evolution"; }
  bool Finished() const override;
  std::vector<TaskSpec> Batch() override;
  std::uint64_t batch_number() const override;
  void Complete(std::vector<v1::EvaluationResult> results) override;
  std::vector<std::unique_ptr<Job>> FollowUps() override;
  std::uint64_t evaluations_done() const override { return evaluations_; }
  void Save(v1::JobState& state) override;

  const HexapodNsga2& algorithm() const { return ea_; }

 private:
  void RecordGeneration();

  static HexapodNsga2 MakeAlgorithm(const ExperimentContext& context, v1::Encoding encoding, const std::string& key,
                                    const v1::JobState* saved);

  std::shared_ptr<const ExperimentContext> context_;
  v1::Encoding encoding_;
  std::uint32_t replicate_;
  HexapodNsga2 ea_;
  bool told_initial_ = false;
  std::uint64_t evaluations_ = 0;
  PartFile rows_;
};

}  // namespace evosig
