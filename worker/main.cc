// evosig-worker: evaluates genomes on the ODE hexapod. `eval` runs one evaluation locally.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "common/transport/curve_keys.h"
#include "common/util/stderr_logger.h"
#include "worker/eval_command.h"
#include "worker/worker_loop.h"

int main(int argc, char** argv) {
  evosig::util::LogToStderr("evosig-worker");
  CLI::App app{
      "evosig worker: hexapod evaluations for the evosig master.\n"
      "  evosig-worker --connect tcp://MASTER:5555   serve a master\n"
      "  evosig-worker eval ...                      evaluate one genome locally"};
  evosig::worker::WorkerOptions options;
  app.add_option("--connect", options.endpoint, "The master's endpoint, e.g. tcp://10.0.0.1:5555");
  app.add_option("--endpoint-file", options.endpoint_file,
                 "The master's rendezvous file (RUN_DIR/master.endpoint), read again at every reconnection");
  app.add_option("--capacity", options.capacity, "Tasks held at once")->capture_default_str()->check(CLI::Range(1, 64));
  app.add_option("--max-silence", options.max_silence_seconds, "Exit after the master is silent this long (s)")
      ->capture_default_str();
  auto* synthetic =
      app.add_flag("--synthetic", options.synthetic, "Benchmark only: answer tasks at once without simulating");
  app.add_flag("--surrogate", options.surrogate,
               "Rehearsals only: a deterministic made-up outcome per genome instead of physics; joins only a run "
               "started with --surrogate")
      ->excludes(synthetic);
  auto* master_key = app.add_option("--master-key", options.master_key_file, "CURVE: the master's public key file")
                         ->check(CLI::ExistingFile);
  auto* key =
      app.add_option("--key", options.key_file, "CURVE: this worker's secret key file")->check(CLI::ExistingFile);
  master_key->needs(key);
  key->needs(master_key);

  std::string keygen_prefix;
  CLI::App* keygen = app.add_subcommand("keygen", "Make a CURVE key pair: PREFIX.key (secret) and PREFIX.pub");
  keygen->add_option("--out", keygen_prefix, "Path prefix of the two files")->required();
  keygen->callback([&] {
    evosig::transport::WriteKeyPair(keygen_prefix, evosig::transport::GenerateCurveKeyPair());
    std::printf("wrote %s.key (keep it secret) and %s.pub (give it to the master's keys/authorized/)\n",
                keygen_prefix.c_str(), keygen_prefix.c_str());
  });
  int exit_code = 0;
  evosig::worker::AddEvalCommand(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  if (app.got_subcommand("eval") || app.got_subcommand("keygen")) return exit_code;
  if (options.endpoint.empty() && options.endpoint_file.empty()) {
    std::fprintf(stderr, "%s", app.help().c_str());
    return 2;
  }
  try {
    return evosig::worker::RunWorker(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
