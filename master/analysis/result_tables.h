// The result CSVs of a run (written by the stage orchestration) read into ordered tables: every
// map is ordered by encoding (direct, cpg, cpg-fb, ann, supg, then any other name alphabetically),
// then replicate / intensity / scenario / generation, so everything written from them is in a
// stable order.
#pragma once

#include <compare>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "master/analysis/beneficial.h"

namespace evosig::analysis {

// An encoding name that sorts in the registry's order (common/genome/encoding.h: the paper's five,
// then those registered), any other name after them, alphabetically.
struct EncodingKey {
  int rank = 0;  // EncodingRank(name)
  std::string name;
  explicit EncodingKey(std::string_view encoding_name);
  auto operator<=>(const EncodingKey&) const = default;
};

// ---- results/evolution.csv
struct RunFinal {
  long long generation = 0;  // the run's last recorded generation
  double champion_displacement = 0.0;
  double evaluations = 0.0;  // cumulative, as recorded in that row
};
struct EvolutionTable {
  std::map<std::pair<EncodingKey, long long>, RunFinal> final_by_run;  // (encoding, replicate)
  // Champion displacement of every replicate, per (encoding, generation).
  std::map<std::pair<EncodingKey, long long>, std::vector<double>> displacement_by_generation;
};
EvolutionTable ReadEvolution(const std::filesystem::path& csv);

// ---- results/signature.csv
struct ReplicateSignature {
  BeneficialCounts counts;
  std::vector<double> f1;  // raw, as stored
  std::vector<double> f2;
  std::vector<bool> genome_unchanged;   // the mutant's genome is the champion's
  std::size_t behaviour_unchanged = 0;  // mutants whose gait and displacement equal the champion's
  double predicted_unchanged = 0.0;     // the champion's (the same on every row)
  std::uint64_t draws = 0;              // operator calls behind all its mutants
};
struct SignatureTable {
  // (encoding, intensity, replicate), in file-row order within a replicate.
  std::map<std::tuple<EncodingKey, double, long long>, ReplicateSignature> by_replicate;
};
SignatureTable ReadSignature(const std::filesystem::path& csv);

// ---- results/recovery.csv
struct RecoveryTable {
  // Proportion of every replicate, per (encoding, scenario, generation).
  std::map<std::tuple<EncodingKey, long long, long long>, std::vector<double>> proportion_by_generation;
};
RecoveryTable ReadRecovery(const std::filesystem::path& csv);

// ---- results/recovery_summary.csv
struct RecoveryOutcome {
  double generations_to_threshold = 0.0;
  double final_proportion = 0.0;
};
struct RecoverySummaryTable {
  std::map<std::tuple<EncodingKey, long long, long long>, RecoveryOutcome> by_run;  // (enc, scenario, replicate)
};
RecoverySummaryTable ReadRecoverySummary(const std::filesystem::path& csv);

// ---- results/gait_frequency.csv
struct GaitFrequencies {
  double count_mean = 0;  // gait_frequency_hz: the authors' count, averaged over the 18 servos
  double count_max = 0;   // gait_frequency_max_hz: the count's maximum over the servos
  double dft_mean = 0;    // gait_frequency_dft_hz: dominant DFT frequency, averaged over the servos
};
struct GaitFrequencyTable {
  std::map<std::pair<EncodingKey, long long>, GaitFrequencies> by_run;  // (enc, replicate) -> Hz
};
GaitFrequencyTable ReadGaitFrequency(const std::filesystem::path& csv);

}  // namespace evosig::analysis
