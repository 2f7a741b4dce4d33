// `evosig-master report DIR` (and the end of `run`): the statistics and the HTML report, with 3-D
// replays of every champion and of the best individual of each of its recovery scenarios. On a run
// that is still going (or stopped), from the rows written so far, and labelled partial.
#pragma once

#include <filesystem>
#include <string>

namespace evosig::report {

// Whether every stage finished: DIR/status.json says so, or (a run from before status files) the
// merged result tables exist.
bool RunFinished(const std::filesystem::path& run_dir);

// Re-evaluates the individuals the report shows in 3-D, writing NAME.trace.csv and NAME.result.json
// into `traces_dir`; returns how many. A replay that does not reproduce its stored row is logged
// as an error and still written.
int WriteReportTraces(const std::filesystem::path& run_dir, const std::filesystem::path& traces_dir);

// The exit code of RunReport (0 written).
int ReportCommand(const std::filesystem::path& run_dir, const std::string& python);

}  // namespace evosig::report
