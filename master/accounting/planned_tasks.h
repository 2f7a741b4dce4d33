// The evaluations an experiment asks for, by stage and encoding, counted from its config alone:
// exactly the tasks the jobs will hand out (reused ones included).
#pragma once

#include "master/accounting/evaluation_tally.h"
#include "proto/experiment.pb.h"

namespace evosig::accounting {

// tasks of each (stage, encoding); the other fields stay 0.
EvaluationTallies PlannedTasks(const v1::ExperimentConfig& config);
// Their sum, every stage included (for progress and ETA).
std::uint64_t PlannedEvaluations(const v1::ExperimentConfig& config);

}  // namespace evosig::accounting
