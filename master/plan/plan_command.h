// `evosig-master plan`: calibrates on this machine, reads what a finished run measured (if given),
// and prints the cost plan (or writes it as JSON).
#pragma once

#include <filesystem>
#include <string>

#include "master/plan/cost_projection.h"
#include "proto/experiment.pb.h"

namespace evosig::plan {

struct PlanOptions {
  PlanRequest request;
  double calibrate_seconds = 20;
  std::filesystem::path run;  // a run directory with usage.textproto, or empty
  bool json = false;          // the CostPlan message as JSON on stdout instead of the text
};

int RunPlan(const v1::ExperimentConfig& config, const PlanOptions& options);

}  // namespace evosig::plan
