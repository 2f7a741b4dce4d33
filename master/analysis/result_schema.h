// The result tables of a run (results/*.csv and the statistics beside them), each declared once: its
// file (or a pattern, for tables written once per quantity) and its columns. The jobs and the
// statistics writer write their headers from here, the readers (result_tables.h) name their columns
// from here, and WriteStatistics writes results/schema.json from here, against which the report
// script checks every table it reads.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace evosig::analysis::schema {

struct Table {
  std::string_view file;  // under results/; '*' and '?' as in a shell pattern
  std::span<const std::string_view> columns;
};

// Column names, shared by the tables that have them.
namespace column {
inline constexpr std::string_view kEncoding = "encoding", kReplicate = "replicate", kGeneration = "generation",
                                  kScenario = "scenario", kEvaluations = "evaluations";
// evolution.csv: per run and generation (protocol §6.1)
inline constexpr std::string_view kChampionDisplacement = "champion_displacement", kChampionAngle = "champion_angle",
                                  kBestObj0 = "best_obj0", kMeanObj2 = "mean_obj2";
// evolution.csv: genome size (issue 21; 0 for Direct, which has no CPPN), the champion's and the
// population's lower median
inline constexpr std::string_view kChampionCppnNeurons = "champion_cppn_neurons",
                                  kChampionCppnConnections = "champion_cppn_connections",
                                  kMedianCppnNeurons = "median_cppn_neurons",
                                  kMedianCppnConnections = "median_cppn_connections";
// champions.csv (protocol §6.2)
inline constexpr std::string_view kDisplacement = "displacement", kAngle = "angle", kGait = "gait",
                                  kCppnNeurons = "cppn_neurons", kCppnConnections = "cppn_connections";
// gait_frequency.csv (protocol §7)
inline constexpr std::string_view kGaitFrequency = "gait_frequency_hz", kGaitFrequencyMax = "gait_frequency_max_hz",
                                  kGaitFrequencyDft = "gait_frequency_dft_hz";
// signature.csv (protocol §6.3, §7)
inline constexpr std::string_view kIntensity = "intensity", kMutant = "mutant",
                                  kParentDisplacement = "parent_displacement",
                                  kMutantDisplacement = "mutant_displacement", kF1 = "f1", kF2 = "f2",
                                  kMutantDead = "mutant_dead", kParentGait = "parent_gait", kMutantGait = "mutant_gait";
// signature.csv (issue 21): the mutant's genome is the champion's; the operator calls behind it (1 unless
// REDRAW); the closed-form chance that one call changes nothing (master/hexapod/unchanged_probability.h)
inline constexpr std::string_view kGenomeUnchanged = "genome_unchanged", kDraws = "draws",
                                  kPredictedUnchanged = "predicted_unchanged";
// stats/unchanged_mutants.csv and stats/signature_medians.csv
inline constexpr std::string_view kBehaviourUnchanged = "behaviour_unchanged", kSubset = "subset",
                                  kF1Median = "f1_median", kF1Q1 = "f1_q1", kF1Q3 = "f1_q3", kF2Median = "f2_median",
                                  kF2Q1 = "f2_q1", kF2Q3 = "f2_q3";
// recovery.csv and recovery_summary.csv (protocol §6.4, §7)
inline constexpr std::string_view kBestDisplacement = "best_displacement", kProportion = "proportion",
                                  kGenerationsTo85 = "generations_to_85", kFinalProportion = "final_proportion";
// The statistics (protocol §8).
inline constexpr std::string_view kEncodingA = "encoding_a", kEncodingB = "encoding_b", kNA = "n_a", kNB = "n_b",
                                  kU = "U", kPValue = "p_value", kEffectSize = "effect_size", kQuantity = "quantity",
                                  kN = "n", kMedian = "median", kQ1 = "q1", kQ3 = "q3", kIqr = "iqr", kValue = "value",
                                  kH = "H", kDf = "df", kReplicates = "replicates",
                                  kLastGenerationMin = "last_generation_min",
                                  kLastGenerationMax = "last_generation_max",
                                  kProportionBeneficial = "proportion_beneficial",
                                  kProportionBeneficialStrict = "proportion_beneficial_strict", kMutants = "mutants",
                                  kDead = "dead", kPoints = "points", kSkippedNonFinite = "skipped_non_finite",
                                  kRegularised = "regularised", kCovF2F2 = "cov_f2_f2", kCovF2F1 = "cov_f2_f1",
                                  kCovF1F1 = "cov_f1_f1", kDensity = "density";
}  // namespace column

namespace detail {
using namespace column;
inline constexpr std::string_view kEvolution[] = {kEncoding,
                                                  kReplicate,
                                                  kGeneration,
                                                  kChampionDisplacement,
                                                  kChampionAngle,
                                                  kBestObj0,
                                                  kMeanObj2,
                                                  kEvaluations,
                                                  kChampionCppnNeurons,
                                                  kChampionCppnConnections,
                                                  kMedianCppnNeurons,
                                                  kMedianCppnConnections};
inline constexpr std::string_view kChampions[] = {kEncoding, kReplicate,   kDisplacement,   kAngle,
                                                  kGait,     kCppnNeurons, kCppnConnections};
inline constexpr std::string_view kGaitFrequencies[] = {kEncoding, kReplicate, kGaitFrequency, kGaitFrequencyMax,
                                                        kGaitFrequencyDft};
inline constexpr std::string_view kSignature[] = {kEncoding,
                                                  kReplicate,
                                                  kIntensity,
                                                  kMutant,
                                                  kParentDisplacement,
                                                  kMutantDisplacement,
                                                  kF1,
                                                  kF2,
                                                  kMutantDead,
                                                  kParentGait,
                                                  kMutantGait,
                                                  kGenomeUnchanged,
                                                  kDraws,
                                                  kPredictedUnchanged};
inline constexpr std::string_view kRecovery[] = {kEncoding,   kReplicate,        kScenario,
                                                 kGeneration, kBestDisplacement, kProportion};
inline constexpr std::string_view kRecoverySummary[] = {kEncoding, kReplicate, kScenario, kGenerationsTo85,
                                                        kFinalProportion};
inline constexpr std::string_view kPairwise[] = {kEncodingA, kEncodingB, kNA, kNB, kU, kPValue, kEffectSize};
inline constexpr std::string_view kMedians[] = {kQuantity, kEncoding, kN, kMedian, kQ1, kQ3, kIqr};
inline constexpr std::string_view kSamples[] = {kQuantity, kEncoding, kValue};
inline constexpr std::string_view kKruskalWallis[] = {kQuantity, kH, kDf, kPValue};
inline constexpr std::string_view kPerformanceTimeline[] = {kEncoding, kGeneration, kN, kMedian, kQ1, kQ3};
inline constexpr std::string_view kScale[] = {kEncoding, kReplicates, kLastGenerationMin, kLastGenerationMax,
                                              kEvaluations};
inline constexpr std::string_view kBeneficial[] = {
    kEncoding, kReplicate, kIntensity, kProportionBeneficial, kProportionBeneficialStrict, kMutants, kDead};
inline constexpr std::string_view kKdeSummary[] = {kEncoding,    kIntensity, kPoints,  kSkippedNonFinite,
                                                   kRegularised, kCovF2F2,   kCovF2F1, kCovF1F1};
inline constexpr std::string_view kKdeGrid[] = {kF2, kF1, kDensity};
inline constexpr std::string_view kUnchangedMutants[] = {
    kEncoding, kReplicate, kIntensity, kMutants, kGenomeUnchanged, kBehaviourUnchanged, kPredictedUnchanged, kDraws};
inline constexpr std::string_view kSignatureMedians[] = {kEncoding, kIntensity, kSubset,   kN,    kF1Median,
                                                         kF1Q1,     kF1Q3,      kF2Median, kF2Q1, kF2Q3};
inline constexpr std::string_view kRecoveryTimeline[] = {kEncoding, kScenario, kGeneration, kN, kMedian, kQ1, kQ3};
}  // namespace detail

inline constexpr Table kEvolution{"evolution.csv", detail::kEvolution};
inline constexpr Table kChampions{"champions.csv", detail::kChampions};
inline constexpr Table kGaitFrequencies{"gait_frequency.csv", detail::kGaitFrequencies};
inline constexpr Table kSignature{"signature.csv", detail::kSignature};
inline constexpr Table kRecovery{"recovery.csv", detail::kRecovery};
inline constexpr Table kRecoverySummary{"recovery_summary.csv", detail::kRecoverySummary};
// Statistics: pairwise Mann-Whitney tables (S1-S5 and the recovered proportions), medians, the
// samples behind the tests, Kruskal-Wallis, timelines, the run's scale, beneficial mutations, KDEs.
inline constexpr Table kSupplementPairwise{"stats/s?_*.csv", detail::kPairwise};
inline constexpr Table kRecoveryPairwise{"stats/recovery_scenario*.csv", detail::kPairwise};
inline constexpr Table kRecoveredProportionPairwise{"stats/recovery_final_proportion_scenario*.csv", detail::kPairwise};
inline constexpr Table kMedians{"stats/medians.csv", detail::kMedians};
inline constexpr Table kSamples{"stats/samples.csv", detail::kSamples};
inline constexpr Table kKruskalWallis{"stats/kruskal_wallis.csv", detail::kKruskalWallis};
inline constexpr Table kPerformanceTimeline{"stats/performance_timeline.csv", detail::kPerformanceTimeline};
inline constexpr Table kRecoveryTimeline{"stats/recovery_timeline.csv", detail::kRecoveryTimeline};
inline constexpr Table kScale{"stats/scale.csv", detail::kScale};
inline constexpr Table kBeneficial{"beneficial.csv", detail::kBeneficial};
inline constexpr Table kKdeSummary{"kde/summary.csv", detail::kKdeSummary};
inline constexpr Table kKdeGrid{"kde/signature_*.csv", detail::kKdeGrid};
// Unchanged mutants (docs/analysis.md): per champion and intensity, the mutants equal to their champion
// (genome; gait and displacement), the predicted share and the operator calls; and the signature
// medians pooled per encoding and intensity over all mutants and over the changed ones.
inline constexpr Table kUnchangedMutants{"stats/unchanged_mutants.csv", detail::kUnchangedMutants};
inline constexpr Table kSignatureMedians{"stats/signature_medians.csv", detail::kSignatureMedians};

inline constexpr const Table* kTables[] = {&kEvolution,
                                           &kChampions,
                                           &kGaitFrequencies,
                                           &kSignature,
                                           &kRecovery,
                                           &kRecoverySummary,
                                           &kSupplementPairwise,
                                           &kRecoveryPairwise,
                                           &kRecoveredProportionPairwise,
                                           &kMedians,
                                           &kSamples,
                                           &kKruskalWallis,
                                           &kPerformanceTimeline,
                                           &kRecoveryTimeline,
                                           &kScale,
                                           &kBeneficial,
                                           &kKdeSummary,
                                           &kKdeGrid,
                                           &kUnchangedMutants,
                                           &kSignatureMedians};

// "encoding,replicate,...": the CSV header line, without the newline.
std::string HeaderLine(const Table& table);
// {"evolution.csv": ["encoding", ...], ..., "encodings": [{"name": "direct", "label": "Direct"}, ...]}:
// every table, and under kEncodingsKey every registered encoding in order, for results/schema.json.
inline constexpr const char* kEncodingsKey = "encodings";
std::string SchemaJson();

}  // namespace evosig::analysis::schema
