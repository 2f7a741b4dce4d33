// Evaluations counted by stage and encoding: how many tasks, how many reused, the physics steps
// and control steps of those evaluated. Kept in checkpoints, so the counts cover the whole
// experiment however often it was resumed; `evosig-master plan` reads them from DIR/usage.textproto.
#pragma once

#include <google/protobuf/repeated_ptr_field.h>

#include <cstdint>
#include <map>
#include <utility>

#include "master/jobs/job.h"
#include "proto/usage.pb.h"

namespace evosig::accounting {

struct EvaluationTally {
  std::uint64_t tasks = 0;          // results told to jobs
  std::uint64_t reused = 0;         // of tasks, results reused instead of evaluated
  std::uint64_t physics_steps = 0;  // of the evaluated results
  // Control steps of the evaluated results: planned (contact_rows) and simulated before a death
  // stopped the run (contact_rows_recorded); their difference is what stopping at death saved.
  std::uint64_t rows_planned = 0, rows_simulated = 0;

  std::uint64_t evaluated() const { return tasks - reused; }
};
using EvaluationTallies = std::map<std::pair<jobs::Stage, v1::Encoding>, EvaluationTally>;

void SaveTallies(const EvaluationTallies& tallies,
                 google::protobuf::RepeatedPtrField<v1::EvaluationTallyMessage>* messages);
// Throws std::invalid_argument naming an unknown stage.
EvaluationTallies LoadTallies(const google::protobuf::RepeatedPtrField<v1::EvaluationTallyMessage>& messages);

}  // namespace evosig::accounting
