// `evosig-master replay`: rebuilds the exact task behind one individual of a run (genome, the run's
// settings from DIR/config.textproto, removed legs, seed), evaluates it again with a trace, and
// checks the result against what the run stored: the row of its table as that table prints it, and
// the stored result file where there is one (champions and recovery individuals), bit for bit.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/eval/evaluate.h"
#include "master/replay/replay_target.h"
#include "proto/evaluation.pb.h"

namespace evosig::replay {

struct ReplayPlan {
  std::string description;  // e.g. "the champion of supg r03"
  v1::EvaluationTask task;
  std::filesystem::path row_file;  // the table holding the stored row (empty for a genome file)
  std::string stored_row;
  std::function<std::string(const v1::EvaluationResult&)> row_of;  // the row a result gives
  std::filesystem::path result_file;                               // empty when none is stored
  std::optional<v1::EvaluationResult> stored_result;
  // The run's tasks were answered by the surrogate (config `surrogate`): so is the replay, never
  // physics on a surrogate result.
  bool surrogate = false;
};

// For a genome file: the removed legs and the seed (no stored row to compare with).
struct GenomeFileTask {
  std::vector<std::uint32_t> removed_legs;
  std::uint64_t seed = 1;
};

// Throws InvalidReplayTarget (or InvalidConfig, ProtoIoError) naming what is missing or wrong.
ReplayPlan PlanReplay(const std::filesystem::path& run_dir, const ReplayTarget& target,
                      const GenomeFileTask& genome_file_task = {});

struct ReplayOutcome {
  v1::EvaluationResult result;
  std::string replayed_row;
  bool row_matches = true;     // also when there is no stored row
  bool result_matches = true;  // also when there is no stored result
};

ReplayOutcome RunReplay(const ReplayPlan& plan, eval::TraceSink* trace);

struct ReplayOptions {
  std::string trace_file;   // default DIR/replays/NAME.trace.csv
  std::string result_file;  // default DIR/replays/NAME.result.json
  GenomeFileTask genome_file_task;
};

// The command: 0 when the replay reproduces the stored row (and result), 1 when it differs, 2 for bad input.
int ReplayCommand(const std::filesystem::path& run_dir, const std::string& what, const ReplayOptions& options);

}  // namespace evosig::replay
