#include "master/plan/measured_run.h"

#include <algorithm>
#include <fstream>
#include <iterator>

#include "common/util/proto_io.h"
#include "master/accounting/usage_file.h"
#include "master/checkpoint/checkpoint_file.h"

namespace evosig::plan {

namespace {

std::uint64_t Lines(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return static_cast<std::uint64_t>(std::count(std::istreambuf_iterator<char>(in), {}, '\n'));
}

std::uint64_t IndividualsIn(const v1::Checkpoint& checkpoint) {
  std::uint64_t n = 0;
  for (const auto& job : checkpoint.jobs()) {
    const v1::Nsga2StateMessage* a = job.has_evolution()  ? &job.evolution().algorithm()
                                     : job.has_recovery() ? &job.recovery().algorithm()
                                                          : nullptr;
    if (a) n += static_cast<std::uint64_t>(a->parents_size() + a->pending_size());
  }
  return n;
}

}  // namespace

double PlannedCheckpointIndividuals(const v1::ExperimentConfig& config) {
  const double runs = static_cast<double>(config.encodings_size()) * config.replicates();
  const double scenarios = config.recovery().enabled() ? config.recovery().scenarios_size() : 0;
  return runs * (1 + scenarios) * 2.0 * config.evolution().population_size();
}

MeasuredRun MeasureRun(const std::filesystem::path& dir) {
  MeasuredRun run;
  run.dir = dir;
  const v1::Checkpoint checkpoint = checkpoint::LoadNewestCheckpoint(dir / "checkpoint");
  if (std::filesystem::exists(dir / accounting::kUsageFileName)) {
    run.usage = accounting::ReadUsage(dir);
  } else {
    // A run whose master is still running (or was killed): its newest checkpoint's counts.
    run.usage.set_evaluations_done(checkpoint.evaluations_done());
    run.usage.set_evaluations_reused(checkpoint.evaluations_reused());
    *run.usage.mutable_tallies() = checkpoint.tallies();
    run.usage.set_checkpoint_bytes(
        checkpoint::CheckpointFiles(dir / "checkpoint").empty()
            ? 0
            : std::filesystem::file_size(checkpoint::CheckpointFiles(dir / "checkpoint").back().second));
  }
  if (checkpoint.config().surrogate()) run.usage.set_surrogate(true);  // also a run still going
  run.tallies = accounting::LoadTallies(run.usage.tallies());
  const auto results = dir / "results";
  if (!std::filesystem::is_directory(results)) throw std::runtime_error("no " + results.string());
  // Tables are merged when the run finishes; before, its rows are in the part files.
  for (const auto& entry : std::filesystem::directory_iterator(results)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    const bool per_row = name == "evolution.csv" || name == "champions.csv" || name == "gait_frequency.csv" ||
                         name == "signature.csv" || name == "recovery.csv" || name == "recovery_summary.csv";
    const std::uint64_t lines = Lines(entry.path());
    if (per_row && lines > 1) {
      // The header is written once whatever the scale: leave it out of the per-row bytes.
      std::ifstream in(entry.path());
      std::string header;
      std::getline(in, header);
      run.bytes_per_row[name] =
          static_cast<double>(entry.file_size() - header.size() - 1) / static_cast<double>(lines - 1);
    } else {
      run.other_results_bytes += entry.file_size();
    }
  }
  for (const auto& sub : {"stats", "kde"})
    if (std::filesystem::is_directory(results / sub))
      for (const auto& entry : std::filesystem::recursive_directory_iterator(results / sub))
        if (entry.is_regular_file()) run.other_results_bytes += entry.file_size();
  std::uint64_t champion_bytes = 0, champion_count = 0;
  if (std::filesystem::is_directory(results / "champions"))
    for (const auto& entry : std::filesystem::directory_iterator(results / "champions")) {
      champion_bytes += entry.file_size();
      const std::string name = entry.path().filename().string();
      if (name.size() <= 12 || name.substr(name.size() - 12) != ".genome.json") continue;
      ++champion_count;
      auto genome = util::ReadJsonFile<v1::Genome>(entry.path().string());
      run.champions[genome.encoding()].push_back(std::move(genome));
    }
  if (champion_count > 0) run.bytes_per_champion = champion_bytes / champion_count;
  run.planned_individuals = PlannedCheckpointIndividuals(checkpoint.config());
  const std::uint64_t individuals = IndividualsIn(checkpoint);
  if (individuals > 0)
    run.checkpoint_bytes_per_individual =
        static_cast<double>(run.usage.checkpoint_bytes()) / static_cast<double>(individuals);
  return run;
}

}  // namespace evosig::plan
