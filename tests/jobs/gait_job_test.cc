#include "master/jobs/gait_job.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/eval/evaluate.h"
#include "common/sim/settings.h"
#include "common/util/proto_io.h"

namespace evosig::jobs {
namespace {

v1::EvaluationResult EvaluateTripod(v1::CpgTiming timing) {
  v1::EvaluationTask task;
  *task.mutable_genome() = util::ReadJsonFile<v1::Genome>(std::string(EVOSIG_TEST_DATA) + "/tripod_direct.json");
  *task.mutable_settings() = sim::DefaultSimulationSettings();
  task.mutable_settings()->set_cpg_timing(timing);
  task.set_record_joint_targets(true);
  sim::StartStateCache cache;
  return eval::Evaluate(task, cache);
}

TEST(GaitFrequency, RecordedTargetsHaveEighteenServosPerControllerCall) {
  const auto r = EvaluateTripod(v1::CPG_TIMING_SIMULATED);
  ASSERT_EQ(r.joint_targets_size(), (1 + 334) * 18);  // the warm-up call at t = 0, then every step
  for (int t = 0; t < 335; ++t) EXPECT_EQ(r.joint_targets(t * 18 + 2), -r.joint_targets(t * 18 + 1));  // s3 = −s2
  // A CPG starts afresh at every call at t = 0: the warm-up leaves the same targets as the first step.
  for (int servo = 0; servo < 18; ++servo) EXPECT_EQ(r.joint_targets(servo), r.joint_targets(18 + servo));
}

TEST(GaitFrequency, TheCpgGaitOscillatesAtOneHertzAndAtFourThirdsWithTheOriginalTiming) {
  const auto settings = sim::DefaultSimulationSettings();
  const auto simulated = ComputeServoFrequencies(EvaluateTripod(v1::CPG_TIMING_SIMULATED), settings);
  const auto original = ComputeServoFrequencies(EvaluateTripod(v1::CPG_TIMING_ORIGINAL_CODE), settings);
  EXPECT_NEAR(simulated.dft_mean, 1.0, 0.05);
  EXPECT_NEAR(original.dft_mean, 4.0 / 3.0, 0.07);
  // Counted, the start-up wiggles of the coupled oscillators add a few maxima to the steady ones
  // (5 s hold 5 periods at 1 Hz, 6.7 at 4/3 Hz), so the count lies a little above the DFT's.
  EXPECT_GE(simulated.count_mean, 0.8);
  EXPECT_LE(simulated.count_mean, 2.0);
  EXPECT_GT(original.count_mean, simulated.count_mean);
  EXPECT_GE(original.count_max, original.count_mean);
}

// A hand-made signal through ComputeServoFrequencies: the count divides by min(time, duration),
// repeats the t = 0 sample as the original records it, and leaves s3 out of the maximum.
TEST(GaitFrequency, CountOfAHandMadeSignal) {
  const auto settings = sim::DefaultSimulationSettings();  // 5 s, 15 ms
  v1::EvaluationResult r;
  const int rows = 334;
  for (int call = 0; call <= rows; ++call)  // call 0: the warm-up at t = 0
    for (int servo = 0; servo < 18; ++servo) {
      const double time = std::max(call - 1, 0) * 0.015;
      double value = 0;
      if (servo == 0)
        value = std::cos(2 * std::numbers::pi * 2.0 * time);  // starts at a maximum: 10 onsets with the repeat
      if (servo == 2) value = std::cos(2 * std::numbers::pi * 3.0 * time);  // an s3 signal, faster
      r.add_joint_targets(value);
    }
  const auto f = ComputeServoFrequencies(r, settings);
  EXPECT_DOUBLE_EQ(f.count_max, 10.0 / 5.0);  // servo 0 only: s3 (servo 2) is not in the maximum
  EXPECT_DOUBLE_EQ(f.count_mean, (10.0 + 15.0) / 5.0 / 18.0);
  EXPECT_NEAR(f.dft_mean, (2.0 + 3.0) / 18.0, 0.01);
}

TEST(GaitFrequency, NoRecordedSignalGivesZero) {
  v1::EvaluationResult r;
  const auto f = ComputeServoFrequencies(r, sim::DefaultSimulationSettings());
  EXPECT_EQ(f.count_mean, 0.0);
  EXPECT_EQ(f.count_max, 0.0);
  EXPECT_EQ(f.dft_mean, 0.0);
}

}  // namespace
}  // namespace evosig::jobs
