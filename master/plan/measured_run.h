// What a finished (or stopped) run measured that a cost plan can scale up: its evaluation tallies
// (reuse share and physics steps per stage and encoding), bytes per row of each result table, the
// checkpoint's bytes per individual, the master's peak memory, and its champions (to calibrate on
// evolved gaits).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "master/accounting/evaluation_tally.h"
#include "proto/experiment.pb.h"
#include "proto/genome.pb.h"
#include "proto/usage.pb.h"

namespace evosig::plan {

struct MeasuredRun {
  std::filesystem::path dir;
  v1::RunUsage usage;
  accounting::EvaluationTallies tallies;
  std::map<std::string, double> bytes_per_row;  // by results/ table file, header excluded
  std::uint64_t other_results_bytes = 0;        // statistics, densities, schema: not one per row
  std::uint64_t bytes_per_champion = 0;         // results/champions/*.json of one champion
  double checkpoint_bytes_per_individual = 0;   // newest checkpoint / individuals it holds
  double planned_individuals = 0;               // PlannedCheckpointIndividuals of the run's own config
  std::map<v1::Encoding, std::vector<v1::Genome>> champions;
};

// The individuals a checkpoint holds at most, as the cost plan counts them: every job of every run
// (evolution and each damage scenario) with its population and a batch of the same size.
double PlannedCheckpointIndividuals(const v1::ExperimentConfig& config);

// A run still running (no usage.textproto yet) is measured from its newest checkpoint.
// Throws std::runtime_error naming what is missing (results, checkpoint).
MeasuredRun MeasureRun(const std::filesystem::path& dir);

}  // namespace evosig::plan
