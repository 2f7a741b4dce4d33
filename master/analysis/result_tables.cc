#include "master/analysis/result_tables.h"

#include <fmt/format.h>

#include <array>

#include "common/genome/encoding.h"
#include "master/analysis/csv_reader.h"
#include "master/analysis/result_schema.h"

namespace evosig::analysis {

namespace column = schema::column;
namespace {

bool ReadFlag(const CsvReader& reader, std::size_t column) {
  const long long value = reader.Integer(column);
  if (value != 0 && value != 1)
    throw CsvError(fmt::format("{}:{}: flag must be 0 or 1, got {}", reader.path().string(), reader.line(), value));
  return value == 1;
}

}  // namespace

EncodingKey::EncodingKey(std::string_view encoding_name)
    : rank(static_cast<int>(genome::EncodingRank(encoding_name))), name(encoding_name) {}

EvolutionTable ReadEvolution(const std::filesystem::path& csv) {
  CsvReader reader(csv, {column::kEncoding, column::kReplicate, column::kGeneration, column::kChampionDisplacement,
                         column::kEvaluations});
  const std::size_t encoding = reader.Column(column::kEncoding), replicate = reader.Column(column::kReplicate),
                    generation = reader.Column(column::kGeneration),
                    displacement = reader.Column(column::kChampionDisplacement),
                    evaluations = reader.Column(column::kEvaluations);
  EvolutionTable table;
  while (reader.Next()) {
    const EncodingKey key(reader.Text(encoding));
    const long long rep = reader.Integer(replicate);
    const long long gen = reader.Integer(generation);
    const double d = reader.Number(displacement);
    RunFinal& last = table.final_by_run.try_emplace({key, rep}, RunFinal{gen, d, 0.0}).first->second;
    if (gen >= last.generation) last = RunFinal{gen, d, reader.Number(evaluations)};
    table.displacement_by_generation[{key, gen}].push_back(d);
  }
  return table;
}

SignatureTable ReadSignature(const std::filesystem::path& csv) {
  CsvReader reader(
      csv, {column::kEncoding, column::kReplicate, column::kIntensity, column::kF1, column::kF2, column::kMutantDead,
            column::kParentDisplacement, column::kMutantDisplacement, column::kParentGait, column::kMutantGait,
            column::kGenomeUnchanged, column::kDraws, column::kPredictedUnchanged});
  const std::size_t encoding = reader.Column(column::kEncoding), replicate = reader.Column(column::kReplicate),
                    intensity = reader.Column(column::kIntensity), f1 = reader.Column(column::kF1),
                    f2 = reader.Column(column::kF2), dead = reader.Column(column::kMutantDead),
                    parent_displacement = reader.Column(column::kParentDisplacement),
                    mutant_displacement = reader.Column(column::kMutantDisplacement),
                    parent_gait = reader.Column(column::kParentGait), mutant_gait = reader.Column(column::kMutantGait),
                    genome_unchanged = reader.Column(column::kGenomeUnchanged), draws = reader.Column(column::kDraws),
                    predicted = reader.Column(column::kPredictedUnchanged);
  SignatureTable table;
  while (reader.Next()) {
    ReplicateSignature& s =
        table.by_replicate[{EncodingKey(reader.Text(encoding)), reader.Number(intensity), reader.Integer(replicate)}];
    const double x = reader.Number(f1), y = reader.Number(f2);
    s.counts.Add(x, y, ReadFlag(reader, dead));
    s.f1.push_back(x);
    s.f2.push_back(y);
    s.genome_unchanged.push_back(ReadFlag(reader, genome_unchanged));
    // The same walk: the displacement and every contact bit as the champion's (equal numbers print equal).
    s.behaviour_unchanged += reader.Number(parent_displacement) == reader.Number(mutant_displacement) &&
                             reader.Text(parent_gait) == reader.Text(mutant_gait);
    const long long calls = reader.Integer(draws);
    if (calls < 1)
      throw CsvError(fmt::format("{}:{}: draws must be >= 1, got {}", reader.path().string(), reader.line(), calls));
    s.draws += static_cast<std::uint64_t>(calls);
    s.predicted_unchanged = reader.Number(predicted);
  }
  return table;
}

RecoveryTable ReadRecovery(const std::filesystem::path& csv) {
  CsvReader reader(
      csv, {column::kEncoding, column::kReplicate, column::kScenario, column::kGeneration, column::kProportion});
  const std::size_t encoding = reader.Column(column::kEncoding), scenario = reader.Column(column::kScenario),
                    generation = reader.Column(column::kGeneration), proportion = reader.Column(column::kProportion);
  reader.Column(column::kReplicate);
  RecoveryTable table;
  while (reader.Next())
    table
        .proportion_by_generation[{EncodingKey(reader.Text(encoding)), reader.Integer(scenario),
                                   reader.Integer(generation)}]
        .push_back(reader.Number(proportion));
  return table;
}

RecoverySummaryTable ReadRecoverySummary(const std::filesystem::path& csv) {
  CsvReader reader(csv, {column::kEncoding, column::kReplicate, column::kScenario, column::kGenerationsTo85,
                         column::kFinalProportion});
  const std::size_t encoding = reader.Column(column::kEncoding), replicate = reader.Column(column::kReplicate),
                    scenario = reader.Column(column::kScenario), generations = reader.Column(column::kGenerationsTo85),
                    final_proportion = reader.Column(column::kFinalProportion);
  RecoverySummaryTable table;
  while (reader.Next())
    table.by_run[{EncodingKey(reader.Text(encoding)), reader.Integer(scenario), reader.Integer(replicate)}] =
        RecoveryOutcome{reader.Number(generations), reader.Number(final_proportion)};
  return table;
}

GaitFrequencyTable ReadGaitFrequency(const std::filesystem::path& csv) {
  CsvReader reader(csv, {column::kEncoding, column::kReplicate, column::kGaitFrequency, column::kGaitFrequencyMax,
                         column::kGaitFrequencyDft});
  const std::size_t encoding = reader.Column(column::kEncoding), replicate = reader.Column(column::kReplicate),
                    count_mean = reader.Column(column::kGaitFrequency),
                    count_max = reader.Column(column::kGaitFrequencyMax),
                    dft_mean = reader.Column(column::kGaitFrequencyDft);
  GaitFrequencyTable table;
  while (reader.Next())
    table.by_run[{EncodingKey(reader.Text(encoding)), reader.Integer(replicate)}] =
        GaitFrequencies{reader.Number(count_mean), reader.Number(count_max), reader.Number(dft_mean)};
  return table;
}

}  // namespace evosig::analysis
