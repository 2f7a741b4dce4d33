#include "experiment/gait_job.h"

#include <gtest/gtest.h>

#include "eval/evaluate.h"
#include "sim/settings.h"
#include "util/proto_io.h"

namespace evosig {
namespace {

v1::EvaluationResult EvaluateTripod(v1::CpgTiming timing) {
  v1::EvaluationTask task;
  *task.mutable_genome() = ReadJsonFile<v1::Genome>(std::string(EVOSIG_TEST_DATA) + "/tripod_direct.json");
  *task.mutable_settings() = DefaultSimulationSettings();
  task.mutable_settings()->set_cpg_timing(timing);
  task.set_record_joint_targets(true);
  StartStateCache cache;
  return Evaluate(task, cache);
}

TEST(GaitFrequency, RecordedTargetsHaveEighteenServosPerControlStep) {
  const auto r = EvaluateTripod(v1::CPG_TIMING_SIMULATED);
  ASSERT_EQ(r.joint_targets_size(), 334 * 18);
  for (int t = 0; t < 334; ++t) EXPECT_EQ(r.joint_targets(t * 18 + 2), -r.joint_targets(t * 18 + 1));  // s3 = −s2
}

TEST(GaitFrequency, TheCpgGaitOscillatesAtOneHertzAndAtFourThirdsWithTheOriginalTiming) {
  EXPECT_NEAR(MeanServoFrequency(EvaluateTripod(v1::CPG_TIMING_SIMULATED), 0.015), 1.0, 0.05);
  EXPECT_NEAR(MeanServoFrequency(EvaluateTripod(v1::CPG_TIMING_ORIGINAL_CODE), 0.015), 4.0 / 3.0, 0.07);
}

TEST(GaitFrequency, NoRecordedSignalGivesZero) {
  v1::EvaluationResult r;
  EXPECT_EQ(MeanServoFrequency(r, 0.015), 0.0);
}

}  // namespace
}  // namespace evosig
