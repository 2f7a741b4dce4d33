// The cost projection from a synthetic calibration and a synthetic measured run (no simulation).
#include "master/plan/cost_projection.h"

#include <gtest/gtest.h>

#include <cmath>

#include "master/accounting/planned_tasks.h"
#include "master/config/config.h"

namespace evosig::plan {
namespace {

std::vector<v1::EncodingCalibration> FlatCalibration(const v1::ExperimentConfig& config, double ms, double steps) {
  std::vector<v1::EncodingCalibration> out;
  for (int e : config.encodings()) {
    v1::EncodingCalibration c;
    c.set_encoding(static_cast<v1::Encoding>(e));
    c.set_random_evaluations(3);
    c.set_random_ms(ms);
    c.set_random_steps(steps);
    out.push_back(c);
  }
  return out;
}

TEST(CostProjection, TasksAreTheConfigsExactlyAndTheCostIsTasksTimesCost) {
  const auto paper = config::Preset("paper");
  const auto plan = ProjectCost(paper, FlatCalibration(paper, 50, 400), nullptr, {.cores = 1000});
  EXPECT_EQ(plan.tasks(), accounting::PlannedEvaluations(paper));
  EXPECT_EQ(plan.stages_size(), 5 * 4);
  // 5 x 20 x (100 x 8001 + 1 + 3000 + 3 x 100 x 10001) tasks at 50 ms, no reuse without a run.
  const double tasks = 5.0 * 20 * (100.0 * 8001 + 1 + 3000 + 3 * 100.0 * 10001);
  EXPECT_DOUBLE_EQ(static_cast<double>(plan.tasks()), tasks);
  EXPECT_NEAR(plan.core_hours(), tasks * 0.05 / 3600, 1e-6 * plan.core_hours());
  EXPECT_DOUBLE_EQ(plan.core_hours(), plan.core_hours_without_reuse());
  EXPECT_NEAR(plan.wall_hours(), plan.core_hours() / 1000, 1e-9);
  EXPECT_EQ(plan.slurm_array_size(), 1000u);
  EXPECT_EQ(plan.results_bytes(), 0u) << "sizes are measured only from a run";
}

TEST(CostProjection, AMeasuredRunGivesReuseStepsAndSizes) {
  const auto demo = config::Preset("demo");
  MeasuredRun run;
  run.dir = "measured";
  for (const auto& [key, planned] : accounting::PlannedTasks(demo)) {
    accounting::EvaluationTally& t = run.tallies[key];
    t.tasks = 1000;
    t.reused = 250;               // a quarter reused
    t.physics_steps = 750 * 200;  // 200 steps per evaluation, half the calibration's
    t.rows_planned = 750 * 334;
    t.rows_simulated = 750 * 167;
  }
  run.bytes_per_row["signature.csv"] = 1000;
  run.checkpoint_bytes_per_individual = 100;
  run.usage.set_checkpoint_bytes(0);
  run.usage.set_master_peak_rss_bytes(1000000);
  const auto plan = ProjectCost(demo, FlatCalibration(demo, 40, 400), &run, {.hours = 0.5});
  for (const auto& s : plan.stages()) {
    EXPECT_DOUBLE_EQ(s.reuse_share(), 0.25);
    EXPECT_DOUBLE_EQ(s.steps_per_evaluation(), 200);
    EXPECT_DOUBLE_EQ(s.ms_per_evaluation(), 20);  // 0.1 ms per step
    EXPECT_DOUBLE_EQ(s.death_saving(), 0.5);
  }
  EXPECT_NEAR(plan.evaluated(), 0.75 * static_cast<double>(plan.tasks()), 1e-6);
  EXPECT_NEAR(plan.core_hours(), plan.evaluated() * 0.02 / 3600, 1e-9);
  EXPECT_EQ(plan.cores(), static_cast<std::uint32_t>(std::ceil(plan.core_hours() / 0.5)));
  // signature.csv: 5 x 2 x 20 x 3 rows of 1000 bytes, and the part files again.
  EXPECT_EQ(plan.results_bytes(), 2u * 5 * 2 * 20 * 3 * 1000);
  // 5 x 2 runs x (1 + 3 scenarios) x 2 x 16 individuals x 100 bytes.
  EXPECT_EQ(plan.checkpoint_bytes(), 5u * 2 * 4 * 2 * 16 * 100);
  EXPECT_EQ(plan.master_memory_bytes(), 1000000u + 3 * plan.checkpoint_bytes());
  // The memory grows only by what the wider config adds to the measured run's own width: at the
  // same width the prediction is the measured peak (the master holds no more than that run did).
  run.planned_individuals = PlannedCheckpointIndividuals(demo);
  EXPECT_EQ(run.planned_individuals, 5.0 * 2 * 4 * 2 * 16);
  EXPECT_EQ(ProjectCost(demo, FlatCalibration(demo, 40, 400), &run, {.hours = 0.5}).master_memory_bytes(), 1000000u);
  run.planned_individuals /= 4;  // a run a quarter as wide
  EXPECT_EQ(ProjectCost(demo, FlatCalibration(demo, 40, 400), &run, {.hours = 0.5}).master_memory_bytes(),
            1000000u + 3 * plan.checkpoint_bytes() * 3 / 4);
}

TEST(CostProjection, NoNumberOfCoresBeatsTheGenerationsInTurn) {
  const auto paper = config::Preset("paper");
  const auto plan = ProjectCost(paper, FlatCalibration(paper, 50, 400), nullptr, {.cores = 10000000});
  EXPECT_NEAR(plan.critical_path_hours(), (8001.0 + 10001.0) * 0.05 / 3600, 1e-9);
  EXPECT_DOUBLE_EQ(plan.wall_hours(), plan.critical_path_hours());
}

TEST(CostProjection, RecoveryStepsCostTheMeanOfItsScenariosRatios) {
  const auto demo = config::Preset("demo");
  std::vector<v1::ScenarioCalibration> scenarios(2);
  scenarios[0].set_step_ratio(0.5);
  scenarios[1].set_step_ratio(0.25);
  const auto plan = ProjectCost(demo, FlatCalibration(demo, 40, 400), nullptr, {}, scenarios);
  for (const auto& s : plan.stages())
    EXPECT_DOUBLE_EQ(s.ms_per_evaluation(), s.stage() == "recovery" ? 40 * 0.375 : 40) << s.stage();
  EXPECT_EQ(plan.scenarios_size(), 2);
}

TEST(CostProjection, AnEncodingWithoutCalibrationIsAnError) {
  const auto paper = config::Preset("paper");
  auto calibration = FlatCalibration(paper, 50, 400);
  calibration.pop_back();
  EXPECT_THROW(ProjectCost(paper, calibration, nullptr, {}), std::invalid_argument);
}

TEST(EvaluationTallies, SurviveTheirMessagesAndRejectAnUnknownStage) {
  accounting::EvaluationTallies tallies;
  tallies[{jobs::Stage::kRecovery, v1::ENCODING_SUPG}] = {10, 3, 4000, 3340, 3000};
  google::protobuf::RepeatedPtrField<v1::EvaluationTallyMessage> messages;
  accounting::SaveTallies(tallies, &messages);
  const auto back = accounting::LoadTallies(messages);
  ASSERT_EQ(back.size(), 1u);
  const auto& t = back.at({jobs::Stage::kRecovery, v1::ENCODING_SUPG});
  EXPECT_EQ(t.tasks, 10u);
  EXPECT_EQ(t.reused, 3u);
  EXPECT_EQ(t.physics_steps, 4000u);
  EXPECT_EQ(t.rows_simulated, 3000u);
  messages[0].set_stage("painting");
  EXPECT_THROW(accounting::LoadTallies(messages), std::invalid_argument);
}

}  // namespace
}  // namespace evosig::plan
