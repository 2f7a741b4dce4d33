#include "master/plan/plan_command.h"

#include <google/protobuf/util/json_util.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <iostream>
#include <optional>

#include "master/plan/calibration.h"

namespace evosig::plan {

int RunPlan(const v1::ExperimentConfig& config, const PlanOptions& options) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("plan"));  // stdout carries the plan alone
  std::optional<MeasuredRun> run;
  if (!options.run.empty()) {
    try {
      run = MeasureRun(options.run);
    } catch (const std::exception& e) {
      spdlog::error("cannot measure the run {}: {}", options.run.string(), e.what());
      return 2;
    }
    if (!run->usage.finished())
      spdlog::warn("the run {} has not finished: its rates cover the stages it reached", options.run.string());
    if (run->usage.surrogate()) {
      // A rehearsal's sizes, checkpoint and memory are real; its evaluations are not: their steps
      // are made up and its champions are a hash's, so the cost is calibrated on random genomes.
      spdlog::warn(
          "the run {} is a SURROGATE rehearsal: its disk, checkpoint and memory are used, not its "
          "evaluation costs or champions",
          options.run.string());
      run->tallies.clear();
      run->champions.clear();
    }
  }
  std::vector<v1::Encoding> encodings;
  for (int e : config.encodings()) encodings.push_back(static_cast<v1::Encoding>(e));
  spdlog::info("calibrating for {:.0f} s on one core ({} encodings{})", options.calibrate_seconds, encodings.size(),
               run && !run->champions.empty() ? ", random genomes and the run's champions" : ", random genomes");
  const auto calibration = Calibrate(config.simulation(), encodings, options.calibrate_seconds,
                                     run ? run->champions : std::map<v1::Encoding, std::vector<v1::Genome>>{});
  std::vector<std::vector<std::uint32_t>> scenarios;
  if (config.recovery().enabled())
    for (const auto& s : config.recovery().scenarios())
      scenarios.push_back({s.removed_legs().begin(), s.removed_legs().end()});
  // A third as long again for the damaged robots, whose steps are cheaper.
  const auto scenario_calibration =
      CalibrateScenarios(config.simulation(), encodings, scenarios, options.calibrate_seconds / 3);
  v1::CostPlan plan = ProjectCost(config, calibration, run ? &*run : nullptr, options.request, scenario_calibration);
  plan.set_calibration_seconds(options.calibrate_seconds);
  if (options.json) {
    std::string json;
    google::protobuf::util::JsonPrintOptions print;
    print.add_whitespace = true;
    print.preserve_proto_field_names = true;
    print.always_print_primitive_fields = true;
    (void)google::protobuf::util::MessageToJsonString(plan, &json, print);
    std::cout << json;
  } else {
    std::cout << FormatCostPlan(plan);
  }
  return 0;
}

}  // namespace evosig::plan
