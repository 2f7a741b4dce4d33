#include "master/report/report_command.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>

#include "common/eval/trace_csv.h"
#include "common/genome/encoding.h"
#include "common/util/atomic_file.h"
#include "common/util/proto_io.h"
#include "master/config/config.h"
#include "master/config/context.h"
#include "master/jobs/results_merge.h"
#include "master/replay/replay.h"
#include "master/report/report_script.h"
#include "proto/status.pb.h"

namespace evosig::report {
namespace {

namespace fs = std::filesystem;

// A copy of the run as far as it got, in DIR/report/partial-run: the config, the champions and
// recovery individuals, and result tables merged from the part files' complete rows.
fs::path PartialSnapshot(const fs::path& run_dir) {
  const fs::path snapshot = run_dir / "report" / "partial-run";
  fs::remove_all(snapshot);
  fs::create_directories(snapshot / "results");
  fs::copy_file(run_dir / "config.textproto", snapshot / "config.textproto");
  for (const char* folder : {"champions", "recovery"})
    if (fs::exists(run_dir / "results" / folder))
      fs::copy(run_dir / "results" / folder, snapshot / "results" / folder, fs::copy_options::recursive);
  config::ExperimentContext context(config::LoadConfigFile((run_dir / "config.textproto").string()), snapshot);
  context.parts_dir = run_dir / "results" / "parts";
  jobs::MergeResults(context);
  return snapshot;
}

std::string PartialLabel(const fs::path& run_dir) {
  const fs::path status_file = run_dir / "status.json";
  if (!fs::exists(status_file)) return "the run has not finished";
  try {
    const auto status = util::ReadJsonFile<v1::RunStatus>(status_file.string());
    const auto& e = status.evaluations();
    return fmt::format("{} of {} evaluations ({:.0f}%) when the status was last written", e.done(), e.planned(),
                       100.0 * e.done() / std::max<std::uint64_t>(e.planned(), 1));
  } catch (const std::exception&) {
    return "the run has not finished";
  }
}

}  // namespace

bool RunFinished(const fs::path& run_dir) {
  const fs::path status_file = run_dir / "status.json";
  if (fs::exists(status_file)) {
    try {
      return util::ReadJsonFile<v1::RunStatus>(status_file.string()).state() == v1::RUN_STATE_FINISHED;
    } catch (const std::exception&) {
      return false;
    }
  }
  return fs::exists(run_dir / "results" / "evolution.csv");
}

int WriteReportTraces(const fs::path& run_dir, const fs::path& traces_dir) {
  fs::remove_all(traces_dir);
  fs::create_directories(traces_dir);
  const v1::ExperimentConfig config = config::LoadConfigFile((run_dir / "config.textproto").string());
  std::vector<std::string> targets;
  for (int e : config.encodings())
    for (std::uint32_t r = 0; r < config.replicates(); ++r) {
      const std::string run = fmt::format("{}/{}", genome::EncodingName(static_cast<v1::Encoding>(e)), r);
      const std::string label =
          fmt::format("{}_{}", genome::EncodingName(static_cast<v1::Encoding>(e)), config::ReplicateLabel(r));
      if (!fs::exists(run_dir / "results" / "champions" / (label + ".genome.json"))) continue;
      targets.push_back(run);
      for (int s = 1; s <= config.recovery().scenarios_size(); ++s)
        if (fs::exists(run_dir / "results" / "recovery" / fmt::format("{}_s{}.best.genome.json", label, s)))
          targets.push_back(fmt::format("{}/scenario={}/best", run, s));
    }
  const auto t0 = std::chrono::steady_clock::now();
  int traced = 0;
  for (const auto& what : targets) {
    try {
      const replay::ReplayTarget target = replay::ParseReplayTarget(what);
      const replay::ReplayPlan plan = replay::PlanReplay(run_dir, target);
      const std::string name = replay::ReplayName(target);
      eval::CsvTraceWriter trace((traces_dir / (name + ".trace.csv")).string());
      const replay::ReplayOutcome outcome = replay::RunReplay(plan, &trace);
      trace.Close();
      util::WriteJsonFile((traces_dir / (name + ".result.json")).string(), outcome.result);
      if (!outcome.row_matches || !outcome.result_matches)
        spdlog::error("report: the replay of {} differs from the stored row: {} instead of {}", plan.description,
                      outcome.replayed_row, plan.stored_row);
      ++traced;
    } catch (const std::exception& e) {
      // One individual the page cannot show (a row not written yet) leaves the others.
      spdlog::warn("report: no 3-D replay of {}: {}", what, e.what());
    }
  }
  spdlog::info("report: {} replays traced in {:.2f} s", traced,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return traced;
}

int ReportCommand(const fs::path& run_dir, const std::string& python) {
  const fs::path out = run_dir / "report";
  const bool finished = RunFinished(run_dir);
  fs::path source = run_dir;
  std::vector<std::string> args = {"--out", out.string()};
  try {
    if (!finished) {
      source = PartialSnapshot(run_dir);
      args.insert(args.end(), {"--partial", PartialLabel(run_dir)});
      spdlog::info("report: the run has not finished; a partial report from the rows written so far");
    }
    // From the run itself: replays read the part files' complete rows, also while the run goes on.
    const fs::path traces = out / "traces";
    WriteReportTraces(run_dir, traces);
    args.insert(args.end(), {"--traces", traces.string()});
  } catch (const std::exception& e) {
    spdlog::error("report: {}", e.what());
    return 1;
  }
  const int code = RunReport(source, python, args);
  // The page holds what it needs of the traces; `evosig-master replay` writes any of them again.
  if (code == 0) fs::remove_all(out / "traces");
  return code;
}

}  // namespace evosig::report
