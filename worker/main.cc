// evosig-worker: evaluates genomes on the ODE hexapod. `eval` runs one evaluation locally.
#include <cstdio>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "eval_command.h"
#include "worker_loop.h"

int main(int argc, char** argv) {
  CLI::App app{"evosig worker: hexapod evaluations for the evosig master.\n"
               "  evosig-worker --connect tcp://MASTER:5555   serve a master\n"
               "  evosig-worker eval ...                      evaluate one genome locally"};
  evosig::WorkerOptions options;
  app.add_option("--connect", options.endpoint, "The master's endpoint, e.g. tcp://10.0.0.1:5555");
  app.add_option("--capacity", options.capacity, "Tasks held at once")->capture_default_str()->check(CLI::Range(1, 64));
  app.add_option("--max-silence", options.max_silence_seconds, "Exit after the master is silent this long (s)")
      ->capture_default_str();
  app.add_flag("--synthetic", options.synthetic, "Benchmark only: answer tasks at once without simulating");
  int exit_code = 0;
  evosig::AddEvalCommand(app, exit_code);
  CLI11_PARSE(app, argc, argv);
  if (app.got_subcommand("eval")) return exit_code;
  if (options.endpoint.empty()) {
    std::fprintf(stderr, "%s", app.help().c_str());
    return 2;
  }
  return evosig::RunWorker(options);
}
