// The cost plan against a finished run (`evosig-master plan --run`).
#include <google/protobuf/text_format.h>
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include "proto/usage.pb.h"
#include "tests/support/run_command.h"
#include "tests/support/smoke_run.h"

namespace evosig {
namespace {

using namespace evosig::testing;

// `evosig-master plan` against a finished smoke run: its task counts must be the run's exactly, by
// stage and encoding, and its CPU cost of the evaluations the run made (after reuse) must be within a
// factor 2 of what the local workers used (docs/deployment.md states the tolerance). CPU time is
// not free of load on these virtual machines: with other tests beside it, a calibration once took
// 82 ms per evaluation where the run's workers had used 46, so the suite runs alone (RUN_SERIAL).
TEST(PlanTest, PredictsTheRunsEvaluationsExactlyAndItsCpuTimeWithinAFactorTwo) {
  RunSmoke("plan_reference", 2);
  const auto dir = RunDirFor("plan_reference");
  const auto json = dir.parent_path() / (dir.filename().string() + ".plan.json");
  const auto run = RunCommand("(" + kMaster + " plan --config " + (dir / "config.textproto").string() + " --run " +
                              dir.string() + " --calibrate 4 --cores 2 --json > " + json.string() + ")");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  v1::CostPlan plan;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(ReadFile(json), &plan).ok()) << ReadFile(json);
  v1::RunUsage usage;
  ASSERT_TRUE(google::protobuf::TextFormat::ParseFromString(ReadFile(dir / "usage.textproto"), &usage));
  ASSERT_TRUE(usage.finished());
  EXPECT_EQ(plan.tasks(), usage.evaluations_done());
  ASSERT_EQ(plan.stages_size(), usage.tallies_size());
  double predicted_cpu_seconds = 0;
  for (const auto& stage : plan.stages()) {
    bool found = false;
    for (const auto& tally : usage.tallies()) {
      if (tally.stage() != stage.stage() || tally.encoding() != stage.encoding()) continue;
      found = true;
      EXPECT_EQ(stage.tasks(), tally.tasks()) << stage.stage() << " " << stage.encoding();
    }
    EXPECT_TRUE(found) << stage.stage() << " " << stage.encoding() << " did not run";
    predicted_cpu_seconds += stage.core_hours() * 3600;
  }
  EXPECT_NEAR(plan.evaluated(), static_cast<double>(usage.incarnation_evaluated()), 1e-6);
  const double actual = usage.local_worker_cpu_seconds();
  EXPECT_GT(predicted_cpu_seconds, actual / 2) << "predicted " << predicted_cpu_seconds << " s, used " << actual;
  EXPECT_LT(predicted_cpu_seconds, actual * 2) << "predicted " << predicted_cpu_seconds << " s, used " << actual;
  EXPECT_GT(plan.results_bytes(), 0u);
  EXPECT_GT(plan.checkpoint_bytes(), 0u);
}

}  // namespace
}  // namespace evosig
