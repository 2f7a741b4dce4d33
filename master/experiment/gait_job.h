// The champion's gait frequency (SPEC §7): the champion is evaluated once more on the intact robot
// with its joint target signals recorded, and the dominant frequency of each of the 18 servo
// signals is averaged, as the paper does ("averaged across 18 servos").
#pragma once

#include <memory>

#include "experiment/context.h"
#include "experiment/job.h"

namespace evosig {

inline constexpr const char* kGaitFrequencyHeader = "encoding,replicate,gait_frequency_hz";

class GaitJob : public Job {
 public:
  GaitJob(std::shared_ptr<const ExperimentContext> context, v1::Encoding encoding, std::uint32_t replicate,
          v1::Genome champion, bool done = false);

  std::string key() const override;
  std::string stage() const override { return "gait"; }
  bool Finished() const override { return done_; }
  std::vector<TaskSpec> Batch() override { return {{champion_, {}, true}}; }
  std::uint64_t batch_number() const override { return 0; }
  void Complete(std::vector<v1::EvaluationResult> results) override;
  std::uint64_t evaluations_done() const override { return done_ ? 1 : 0; }
  void Save(v1::JobState& state) override;

 private:
  std::shared_ptr<const ExperimentContext> context_;
  v1::Encoding encoding_;
  std::uint32_t replicate_;
  v1::Genome champion_;
  bool done_;
};

// Mean over the 18 servos of the dominant frequency of each target signal (Hz); 0 without samples.
double MeanServoFrequency(const v1::EvaluationResult& result, double control_step);

}  // namespace evosig
