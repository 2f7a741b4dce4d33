// The result tables of a run (results/*.csv), each declared once: its file and its columns. The jobs
// write their headers from here, the readers (result_tables.h) name their columns from here, and
// MergeResults writes results/schema.json from here, against which the report script checks every
// column it reads.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace evosig::schema {

struct Table {
  std::string_view file;  // under results/
  std::span<const std::string_view> columns;
};

// Column names, shared by the tables that have them.
namespace column {
inline constexpr std::string_view kEncoding = "encoding", kReplicate = "replicate", kGeneration = "generation",
                                  kScenario = "scenario", kEvaluations = "evaluations";
// evolution.csv: per run and generation (protocol §6.1)
inline constexpr std::string_view kChampionDisplacement = "champion_displacement", kChampionAngle = "champion_angle",
                                  kBestObj0 = "best_obj0", kMeanObj2 = "mean_obj2";
// champions.csv (protocol §6.2)
inline constexpr std::string_view kDisplacement = "displacement", kAngle = "angle", kGait = "gait";
// gait_frequency.csv (protocol §7)
inline constexpr std::string_view kGaitFrequency = "gait_frequency_hz", kGaitFrequencyMax = "gait_frequency_max_hz",
                                  kGaitFrequencyDft = "gait_frequency_dft_hz";
// signature.csv (protocol §6.3, §7)
inline constexpr std::string_view kIntensity = "intensity", kMutant = "mutant",
                                  kParentDisplacement = "parent_displacement",
                                  kMutantDisplacement = "mutant_displacement", kF1 = "f1", kF2 = "f2",
                                  kMutantDead = "mutant_dead", kParentGait = "parent_gait", kMutantGait = "mutant_gait";
// recovery.csv and recovery_summary.csv (protocol §6.4, §7)
inline constexpr std::string_view kBestDisplacement = "best_displacement", kProportion = "proportion",
                                  kGenerationsTo85 = "generations_to_85", kFinalProportion = "final_proportion";
}  // namespace column

namespace detail {
using namespace column;
inline constexpr std::string_view kEvolution[] = {kEncoding,      kReplicate, kGeneration, kChampionDisplacement,
                                                  kChampionAngle, kBestObj0,  kMeanObj2,   kEvaluations};
inline constexpr std::string_view kChampions[] = {kEncoding, kReplicate, kDisplacement, kAngle, kGait};
inline constexpr std::string_view kGaitFrequencies[] = {kEncoding, kReplicate, kGaitFrequency, kGaitFrequencyMax,
                                                        kGaitFrequencyDft};
inline constexpr std::string_view kSignature[] = {kEncoding,           kReplicate,          kIntensity, kMutant,
                                                  kParentDisplacement, kMutantDisplacement, kF1,        kF2,
                                                  kMutantDead,         kParentGait,         kMutantGait};
inline constexpr std::string_view kRecovery[] = {kEncoding,   kReplicate,        kScenario,
                                                 kGeneration, kBestDisplacement, kProportion};
inline constexpr std::string_view kRecoverySummary[] = {kEncoding, kReplicate, kScenario, kGenerationsTo85,
                                                        kFinalProportion};
}  // namespace detail

inline constexpr Table kEvolution{"evolution.csv", detail::kEvolution};
inline constexpr Table kChampions{"champions.csv", detail::kChampions};
inline constexpr Table kGaitFrequencies{"gait_frequency.csv", detail::kGaitFrequencies};
inline constexpr Table kSignature{"signature.csv", detail::kSignature};
inline constexpr Table kRecovery{"recovery.csv", detail::kRecovery};
inline constexpr Table kRecoverySummary{"recovery_summary.csv", detail::kRecoverySummary};
inline constexpr const Table* kTables[] = {&kEvolution, &kChampions, &kGaitFrequencies,
                                           &kSignature, &kRecovery,  &kRecoverySummary};

// "encoding,replicate,...": the CSV header line, without the newline.
std::string HeaderLine(const Table& table);
// {"evolution.csv": ["encoding", ...], ...}: every table, for results/schema.json.
std::string SchemaJson();

}  // namespace evosig::schema
