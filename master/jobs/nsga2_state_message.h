// NSGA-II state <-> its checkpoint message.
#pragma once

#include "master/jobs/nsga2_job.h"
#include "proto/checkpoint.pb.h"

namespace evosig::jobs {

v1::Nsga2StateMessage Nsga2StateToMessage(const HexapodNsga2::StateT& state);
HexapodNsga2::StateT Nsga2StateFromMessage(const v1::Nsga2StateMessage& message);  // throws std::invalid_argument

}  // namespace evosig::jobs
