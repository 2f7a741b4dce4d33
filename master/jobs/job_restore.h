// Rebuilds a job from its checkpoint state.
#pragma once

#include <memory>

#include "master/config/context.h"
#include "master/jobs/job.h"

namespace evosig::jobs {

// Throws std::invalid_argument for a state that does not fit the experiment.
std::unique_ptr<Job> RestoreJob(std::shared_ptr<const config::ExperimentContext> context, const v1::JobState& state);

}  // namespace evosig::jobs
