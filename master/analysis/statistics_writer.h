// Turns the result CSVs of a run directory into the tables and density grids of the report
// (protocol §7–§8). A pure function of DIR/results/*.csv: it can be rerun at any time and writes
// byte-identical files for identical inputs. docs/analysis.md lists every file and column.
#pragma once

#include <cstddef>
#include <filesystem>

namespace evosig::analysis {

struct StatisticsOptions {
  double signature_f1_lo = -2.0;  // y range of the signature density (protocol §7 default [-2, 1])
  double signature_f1_hi = 1.0;
  std::size_t grid_points = 100;  // per axis
};

// Reads results/{evolution,signature,recovery,recovery_summary}.csv (each one that exists; a
// missing file skips its part with a log line) and writes
//   results/beneficial.csv, results/stats/*.csv, results/kde/*.csv,
// each atomically. Files a previous call wrote that this call has no input for are removed, so
// the outputs always match the current inputs. Throws CsvError (file:line: what) on a malformed
// CSV and std::runtime_error on an I/O failure; nothing is written then.
void WriteStatistics(const std::filesystem::path& run_dir, const StatisticsOptions& options);
void WriteStatistics(const std::filesystem::path& run_dir);

}  // namespace evosig::analysis
