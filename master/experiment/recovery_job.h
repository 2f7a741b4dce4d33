// Stage 4 (SPEC §6.4): for one damage scenario, a population of mutants of the champion evolves on
// the damaged robot. Each generation records the best displacement with |δ| within the champion
// rule's angle over the champion's intact displacement; at the end, the generations to reach the
// threshold (G_d when never) and the final proportion.
#pragma once

#include <memory>

#include "analysis/recovery_metrics.h"
#include "experiment/context.h"
#include "experiment/evolution_job.h"
#include "experiment/job.h"
#include "experiment/part_file.h"

namespace evosig {

inline constexpr const char* kRecoveryHeader = "encoding,replicate,scenario,generation,best_displacement,proportion";
inline constexpr const char* kRecoverySummaryHeader = "encoding,replicate,scenario,generations_to_85,final_proportion";

class RecoveryJob : public Job {
 public:
  // `scenario` indexes config.recovery.scenarios; it is written 1-based as in the paper.
  RecoveryJob(std::shared_ptr<const ExperimentContext> context, v1::Encoding encoding, std::uint32_t replicate,
              int scenario, const v1::Genome& champion, double intact_displacement);
  // The job as a checkpoint recorded it.
  RecoveryJob(std::shared_ptr<const ExperimentContext> context, const v1::JobState& saved);

  std::string key() const override;
  std::string stage() const override { return "recovery"; }
  bool Finished() const override;
  std::vector<TaskSpec> Batch() override;
  std::uint64_t batch_number() const override;
  void Complete(std::vector<v1::EvaluationResult> results) override;
  std::uint64_t evaluations_done() const override { return evaluations_; }
  void Save(v1::JobState& state) override;

 private:
  std::string Label() const;
  static std::string KeyOf(v1::Encoding encoding, std::uint32_t replicate, int scenario);
  static std::string LabelOf(v1::Encoding encoding, std::uint32_t replicate, int scenario);
  static std::vector<v1::Genome> InitialMutants(const ExperimentContext& context, const std::string& key,
                                                const v1::Genome& champion);

  std::shared_ptr<const ExperimentContext> context_;
  v1::Encoding encoding_;
  std::uint32_t replicate_;
  int scenario_;
  std::vector<std::uint32_t> removed_legs_;
  double intact_displacement_;
  HexapodNsga2 ea_;
  bool told_initial_ = false;
  std::uint64_t evaluations_ = 0;
  std::vector<analysis::RecoveryPoint> proportions_;  // per generation, for the summary
  PartFile rows_;
};

}  // namespace evosig
