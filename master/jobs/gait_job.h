// The champion's gait frequency (protocol §7): the champion is evaluated once more on the intact robot
// with its joint target signals recorded. Per servo, the frequency is counted as the authors'
// Simu::servo_frequency() counts it (descending onsets per second) and, beside it, taken as the
// dominant DFT frequency; each is averaged over the 18 servos as the paper does ("averaged across
// 18 servos"), and the count's maximum over the servos (what servo_frequency() returns) is kept too.
#pragma once

#include <memory>

#include "master/config/context.h"
#include "master/jobs/job.h"

namespace evosig::jobs {

class GaitJob : public Job {
 public:
  GaitJob(std::shared_ptr<const config::ExperimentContext> context, v1::Encoding encoding, std::uint32_t replicate,
          v1::Genome champion, bool done = false);

  std::string key() const override;
  Stage stage() const override { return Stage::kGait; }
  v1::Encoding encoding() const override { return encoding_; }
  bool Finished() const override { return done_; }
  std::vector<TaskSpec> Batch() override { return {{champion_, {}, true}}; }
  std::uint64_t batch_number() const override { return 0; }
  void Complete(std::vector<v1::EvaluationResult> results) override;
  std::uint64_t evaluations_done() const override { return done_ ? 1 : 0; }
  void Save(v1::JobState& state) override;

 private:
  std::shared_ptr<const config::ExperimentContext> context_;
  v1::Encoding encoding_;
  std::uint32_t replicate_;
  v1::Genome champion_;
  bool done_;
};

struct ServoFrequencies {
  double count_mean = 0;  // Hz, mean over the 18 servos of the descending onsets per second
  double count_max = 0;   // Hz, the largest count over the s1 and s2 servos (the original records s3 as 0)
  double dft_mean = 0;    // Hz, mean over the 18 servos of the dominant DFT frequency
};

// From the joint targets a re-evaluation recorded (all 0 without samples). The count runs over the
// signal of every controller call as the original records it (with the warm-up call, the t = 0
// targets twice), and divides by min(simulated time, duration).
ServoFrequencies ComputeServoFrequencies(const v1::EvaluationResult& result, const v1::SimulationSettings& settings);

}  // namespace evosig::jobs
