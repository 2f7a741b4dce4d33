#include "master/jobs/job_restore.h"

#include <stdexcept>

#include "master/jobs/evolution_job.h"
#include "master/jobs/gait_job.h"
#include "master/jobs/recovery_job.h"
#include "master/jobs/signature_job.h"

namespace evosig::jobs {

std::unique_ptr<Job> RestoreJob(std::shared_ptr<const config::ExperimentContext> context, const v1::JobState& state) {
  if (state.replicate() >= context->config.replicates())
    throw std::invalid_argument("checkpoint names replicate " + std::to_string(state.replicate()) +
                                " beyond the config's " + std::to_string(context->config.replicates()));
  switch (state.kind_case()) {
    case v1::JobState::kEvolution:
      return std::make_unique<EvolutionJob>(std::move(context), state.encoding(), state.replicate(), &state);
    case v1::JobState::kSignature:
      return std::make_unique<SignatureJob>(std::move(context), state.encoding(), state.replicate(),
                                            state.signature().champion(), state.signature().champion_result(),
                                            state.signature().done());
    case v1::JobState::kRecovery:
      if (static_cast<int>(state.recovery().scenario()) >= context->config.recovery().scenarios_size())
        throw std::invalid_argument("checkpoint names a damage scenario the config does not have");
      return std::make_unique<RecoveryJob>(std::move(context), state);
    case v1::JobState::kGait:
      return std::make_unique<GaitJob>(std::move(context), state.encoding(), state.replicate(), state.gait().champion(),
                                       state.gait().done());
    default:
      throw std::invalid_argument("checkpoint holds a job of unknown kind");
  }
}

}  // namespace evosig::jobs
