// The bill of an experiment before it is booked: its exact task counts by stage and encoding
// (master/accounting/planned_tasks.h), the evaluations left after reuse, their CPU cost on this machine,
// the wall time on N cores (or the cores for H hours), disk, master memory and the Slurm array.
//
// Costs: ms per evaluation = (CPU ms per physics step, calibrated per encoding) x (physics steps
// per evaluation of that stage and encoding). Steps per evaluation and the reuse share come from a
// measured run when one is given (evolved gaits live longer than random ones, and reuse depends on
// the operators' rates), else from the calibration's random genomes with no reuse.
#pragma once

#include <string>
#include <vector>

#include "master/plan/measured_run.h"
#include "proto/experiment.pb.h"
#include "proto/usage.pb.h"

namespace evosig::plan {

struct PlanRequest {
  std::uint32_t cores = 0;  // wall time on this many cores...
  double hours = 0;         // ...or the cores needed to finish in this many hours
};

// `scenarios`: the damage scenarios' step ratios (CalibrateScenarios); none means 1 (as intact).
v1::CostPlan ProjectCost(const v1::ExperimentConfig& config, const std::vector<v1::EncodingCalibration>& calibration,
                         const MeasuredRun* run, const PlanRequest& request,
                         const std::vector<v1::ScenarioCalibration>& scenarios = {});

// The plan as a reader wants it: tables and a few lines, numbers with units.
std::string FormatCostPlan(const v1::CostPlan& plan);

}  // namespace evosig::plan
