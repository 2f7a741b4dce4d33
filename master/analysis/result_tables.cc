#include "master/analysis/result_tables.h"

#include <fmt/format.h>

#include <array>

#include "master/analysis/csv_reader.h"

namespace evosig::analysis {
namespace {

constexpr std::array<std::string_view, 5> kPaperOrder = {"direct", "cpg", "cpg-fb", "ann", "supg"};

bool ReadFlag(const CsvReader& reader, std::size_t column) {
  const long long value = reader.Integer(column);
  if (value != 0 && value != 1)
    throw CsvError(fmt::format("{}:{}: flag must be 0 or 1, got {}", reader.path().string(), reader.line(), value));
  return value == 1;
}

}  // namespace

EncodingKey::EncodingKey(std::string_view encoding_name) : rank(5), name(encoding_name) {
  for (std::size_t i = 0; i < kPaperOrder.size(); ++i)
    if (kPaperOrder[i] == encoding_name) rank = static_cast<int>(i);
}

EvolutionTable ReadEvolution(const std::filesystem::path& csv) {
  CsvReader reader(csv, {"encoding", "replicate", "generation", "champion_displacement", "evaluations"});
  const std::size_t encoding = reader.Column("encoding"), replicate = reader.Column("replicate"),
                    generation = reader.Column("generation"), displacement = reader.Column("champion_displacement"),
                    evaluations = reader.Column("evaluations");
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
  CsvReader reader(csv, {"encoding", "replicate", "intensity", "f1", "f2", "mutant_dead"});
  const std::size_t encoding = reader.Column("encoding"), replicate = reader.Column("replicate"),
                    intensity = reader.Column("intensity"), f1 = reader.Column("f1"), f2 = reader.Column("f2"),
                    dead = reader.Column("mutant_dead");
  SignatureTable table;
  while (reader.Next()) {
    ReplicateSignature& s =
        table.by_replicate[{EncodingKey(reader.Text(encoding)), reader.Number(intensity), reader.Integer(replicate)}];
    const double x = reader.Number(f1), y = reader.Number(f2);
    s.counts.Add(x, y, ReadFlag(reader, dead));
    s.f1.push_back(x);
    s.f2.push_back(y);
  }
  return table;
}

RecoveryTable ReadRecovery(const std::filesystem::path& csv) {
  CsvReader reader(csv, {"encoding", "replicate", "scenario", "generation", "proportion"});
  const std::size_t encoding = reader.Column("encoding"), scenario = reader.Column("scenario"),
                    generation = reader.Column("generation"), proportion = reader.Column("proportion");
  reader.Column("replicate");
  RecoveryTable table;
  while (reader.Next())
    table
        .proportion_by_generation[{EncodingKey(reader.Text(encoding)), reader.Integer(scenario),
                                   reader.Integer(generation)}]
        .push_back(reader.Number(proportion));
  return table;
}

RecoverySummaryTable ReadRecoverySummary(const std::filesystem::path& csv) {
  CsvReader reader(csv, {"encoding", "replicate", "scenario", "generations_to_85", "final_proportion"});
  const std::size_t encoding = reader.Column("encoding"), replicate = reader.Column("replicate"),
                    scenario = reader.Column("scenario"), generations = reader.Column("generations_to_85"),
                    final_proportion = reader.Column("final_proportion");
  RecoverySummaryTable table;
  while (reader.Next())
    table.by_run[{EncodingKey(reader.Text(encoding)), reader.Integer(scenario), reader.Integer(replicate)}] =
        RecoveryOutcome{reader.Number(generations), reader.Number(final_proportion)};
  return table;
}

GaitFrequencyTable ReadGaitFrequency(const std::filesystem::path& csv) {
  CsvReader reader(csv,
                   {"encoding", "replicate", "gait_frequency_hz", "gait_frequency_max_hz", "gait_frequency_dft_hz"});
  const std::size_t encoding = reader.Column("encoding"), replicate = reader.Column("replicate"),
                    count_mean = reader.Column("gait_frequency_hz"), count_max = reader.Column("gait_frequency_max_hz"),
                    dft_mean = reader.Column("gait_frequency_dft_hz");
  GaitFrequencyTable table;
  while (reader.Next())
    table.by_run[{EncodingKey(reader.Text(encoding)), reader.Integer(replicate)}] =
        GaitFrequencies{reader.Number(count_mean), reader.Number(count_max), reader.Number(dft_mean)};
  return table;
}

}  // namespace evosig::analysis
