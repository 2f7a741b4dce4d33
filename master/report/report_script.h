// The report script (make_report.py): where it is, and running it after rebuilding the statistics.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace evosig::report {

// Exit code of make_report.py when it wrote the page but no figures (matplotlib not importable).
inline constexpr int kReportWithoutFigures = 3;

// The report script: $EVOSIG_REPORT_SCRIPT if set, else master/report/make_report.py of the source
// tree this binary was built from.
std::filesystem::path ReportScriptPath();

// WriteStatistics(run_dir), then `python make_report.py run_dir` (argv, no shell). Returns 0 when
// the report was written (also when only its figures were skipped, which is logged as a warning
// naming the missing matplotlib), 1 when the statistics failed (malformed CSV: logged with file and
// line), the script is missing, the interpreter cannot be started, or the script failed.
// The interpreter with Debian's numpy and matplotlib (not the first python3 on some PATHs).
inline constexpr const char* kDefaultPython = "/usr/bin/python3";

// `script_args` follow the run directory on the script's command line (e.g. --out, --traces, --partial).
int RunReport(const std::filesystem::path& run_dir, const std::string& python,
              const std::vector<std::string>& script_args = {});

}  // namespace evosig::report
