// Tasks shared by the simulator tests.
#pragma once

#include <string>

#include "common/eval/evaluate.h"
#include "common/genome/encoding.h"
#include "common/genome/random_genome.h"
#include "common/sim/settings.h"
#include "common/util/proto_io.h"

namespace evosig::testing {

inline std::string DataFile(const std::string& name) { return std::string(EVOSIG_TEST_DATA) + "/" + name; }

inline v1::EvaluationTask TaskFor(const v1::Genome& genome, std::vector<std::uint32_t> removed = {}) {
  v1::EvaluationTask task;
  task.set_task_id(7);
  *task.mutable_genome() = genome;
  *task.mutable_settings() = sim::DefaultSimulationSettings();
  for (auto leg : removed) task.add_removed_legs(leg);
  task.set_seed(1);
  return task;
}

inline v1::Genome TripodGenome() { return util::ReadJsonFile<v1::Genome>(DataFile("tripod_direct.json")); }
inline v1::Genome StillGenome() { return util::ReadJsonFile<v1::Genome>(DataFile("still_direct.json")); }

}  // namespace evosig::testing
