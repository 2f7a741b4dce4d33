// The evaluation task of one position of a job's batch, as the scheduler sends it and as
// `evosig-master replay` rebuilds it: the ODE seed depends on what is evaluated (experiment seed,
// job key, batch number, position), never on when or where.
#pragma once

#include <cstdint>
#include <string>

#include "master/jobs/job.h"
#include "proto/evaluation.pb.h"

namespace evosig::jobs {

std::uint64_t TaskSeed(std::uint64_t experiment_seed, const std::string& job_key, std::uint64_t batch,
                       std::uint64_t position);

// `settings` complete (the experiment's simulation settings); the task id is left 0.
v1::EvaluationTask MakeEvaluationTask(TaskSpec spec, const v1::SimulationSettings& settings, std::uint64_t seed);

}  // namespace evosig::jobs
