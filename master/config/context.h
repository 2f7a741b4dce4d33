// What every job of one experiment shares: the config, the derived library settings and the run
// directory's layout.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "master/hexapod/champion.h"
#include "master/hexapod/genome_variation.h"
#include "master/hexapod/hexapod_objectives.h"
#include "proto/experiment.pb.h"

namespace evosig::config {

struct ExperimentContext {
  explicit ExperimentContext(v1::ExperimentConfig config, std::filesystem::path run_dir);

  v1::ExperimentConfig config;
  std::filesystem::path run_dir;
  std::filesystem::path results_dir;  // run_dir/results
  std::filesystem::path parts_dir;    // run_dir/results/parts: each job's own rows
  hexapod::GenomeVariationSettings variation;
  hexapod::ChampionSettings champion;
  std::shared_ptr<const hexapod::HexapodObjectiveFunction> objectives;

  // A seed for the stream named `key` (a job key plus a purpose), from the experiment's seed.
  std::uint64_t SeedFor(const std::string& key) const;
};

// "r03"-style replicate label used in keys and file names.
std::string ReplicateLabel(std::uint32_t replicate);

}  // namespace evosig::config
