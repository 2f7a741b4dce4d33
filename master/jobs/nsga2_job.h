// What the evolution and recovery jobs share: one NSGA-II run on one robot variant, one batch per
// generation, a part file with one row per generation. Subclasses say what a generation records.
#pragma once

#include <memory>

#include "master/config/context.h"
#include "master/jobs/job.h"
#include "master/jobs/part_file.h"
#include "master/moea/nsga2.h"
#include "proto/checkpoint.pb.h"

namespace evosig::jobs {

using HexapodNsga2 = moea::Nsga2<v1::Genome, v1::EvaluationResult>;

// The algorithm's progress that a checkpoint keeps besides its NSGA-II state.
struct Nsga2JobProgress {
  bool told_initial = false;
  std::uint64_t evaluations = 0;
};

class Nsga2Job : public Job {
 public:
  bool Finished() const override { return progress_.told_initial && ea_.generation() >= generations_; }
  std::vector<TaskSpec> Batch() override;
  // 0 for the initial population, then the generation being made.
  std::uint64_t batch_number() const override { return progress_.told_initial ? ea_.generation() + 1 : 0; }
  void Complete(std::vector<v1::EvaluationResult> results) override;
  // The parents' outcomes: a child no variation changed is its parent again.
  std::vector<KnownResult> KnownResults() const override;
  std::uint64_t evaluations_done() const override { return progress_.evaluations; }
  v1::Encoding encoding() const override { return encoding_; }
  const HexapodNsga2& algorithm() const { return ea_; }

 protected:
  // `saved_rows_bytes`: the part file is cut back to it (rows after the checkpoint are redone);
  // a fresh job starts from an empty file.
  Nsga2Job(std::shared_ptr<const config::ExperimentContext> context, v1::Encoding encoding, std::uint32_t replicate,
           HexapodNsga2 algorithm, std::vector<std::uint32_t> removed_legs, std::uint64_t generations,
           std::filesystem::path rows, Nsga2JobProgress progress, std::uint64_t saved_rows_bytes);

  // After each Tell: append this generation's row (and anything else) to rows_.
  virtual void RecordGeneration() = 0;
  // Fills the algorithm, told_initial and evaluations of a checkpoint message.
  template <typename M>
  void SaveAlgorithm(M& message) const;

  static HexapodNsga2 MakeAlgorithm(const config::ExperimentContext& context, v1::Encoding encoding, std::uint64_t seed,
                                    std::vector<v1::Genome> initial = {});
  static HexapodNsga2 RestoreAlgorithm(const config::ExperimentContext& context, v1::Encoding encoding,
                                       const v1::Nsga2StateMessage& saved);

  std::shared_ptr<const config::ExperimentContext> context_;
  v1::Encoding encoding_;
  std::uint32_t replicate_;
  HexapodNsga2 ea_;
  std::vector<std::uint32_t> removed_legs_;
  std::uint64_t generations_;
  Nsga2JobProgress progress_;
  PartFile rows_;
};

}  // namespace evosig::jobs
