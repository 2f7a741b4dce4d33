// evosig-worker: evaluates genomes on the ODE hexapod. `eval` runs one evaluation locally.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "eval_command.h"

int main(int argc, char** argv) {
  CLI::App app{"evosig worker: hexapod evaluations for the evosig master"};
  app.require_subcommand(1);
  int exit_code = 0;
  evosig::AddEvalCommand(app, exit_code);
  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
