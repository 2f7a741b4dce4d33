// evosig-analyze DIR [--python INTERPRETER]: rebuild the statistics and the HTML report of a run
// directory from its result CSVs (the same as `evosig-master report DIR`).
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "analysis/report_runner.h"

int main(int argc, char** argv) {
  CLI::App app{"Rebuild results/stats, results/kde and report/index.html of an evosig run directory"};
  std::filesystem::path run_dir;
  std::string python = "/usr/bin/python3";
  app.add_option("run_dir", run_dir, "run directory (holds results/ and config.textproto)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--python", python, "Python interpreter with numpy (and matplotlib for figures)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  return evosig::analysis::RunReport(run_dir, python);
}
