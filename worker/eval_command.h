// `evosig-worker eval`: one evaluation from the command line, printed as JSON.
#pragma once

#include <CLI/CLI.hpp>

namespace evosig::worker {

// Adds the subcommand; its callback sets `exit_code`.
void AddEvalCommand(CLI::App& app, int& exit_code);

}  // namespace evosig::worker
