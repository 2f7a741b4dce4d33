// What may change between a run and its resume. Safe: cluster.*, checkpoint.*, name (they do not
// touch any result), and more generations for a stage none of whose runs has finished yet.
#pragma once

#include <string>
#include <vector>

#include "proto/checkpoint.pb.h"

namespace evosig::config {

// The changed fields of `wanted` against the checkpoint's config, as field paths. Throws
// InvalidConfig naming the first unsafe one.
std::vector<std::string> ResumeConfigChanges(const v1::Checkpoint& checkpoint, const v1::ExperimentConfig& wanted);

}  // namespace evosig::config
