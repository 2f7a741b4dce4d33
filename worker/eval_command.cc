#include "worker/eval_command.h"

#include <google/protobuf/text_format.h>
#include <google/protobuf/util/json_util.h>
#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "common/eval/evaluate.h"
#include "common/eval/trace_csv.h"
#include "common/genome/encoding.h"
#include "common/genome/random_genome.h"
#include "common/genome/validate.h"
#include "common/sim/settings.h"
#include "common/util/disk_full.h"
#include "common/util/proto_io.h"

namespace evosig::worker {
namespace {

struct EvalOptions {
  std::string encoding;
  std::string genome_file;
  bool random_genome = false;
  std::uint64_t seed = 1;
  std::vector<int> damage;
  std::string trace_file;
  std::string settings_file;
  std::string save_genome;
};

int RunEval(const EvalOptions& o) {
  v1::Genome genome;
  if (!o.genome_file.empty()) {
    genome = util::ReadJsonFile<v1::Genome>(o.genome_file);
    if (!o.encoding.empty() && genome::EncodingName(genome.encoding()) != o.encoding)
      throw std::runtime_error("--encoding " + o.encoding + " does not match the genome file's encoding " +
                               std::string(genome::EncodingName(genome.encoding())));
  } else {
    auto encoding = genome::EncodingFromName(o.encoding);
    if (!encoding) throw std::runtime_error("--random-genome needs --encoding " + genome::EncodingChoices());
    random::Rng rng(o.seed);
    genome = genome::RandomGenome(*encoding, rng);
  }
  if (!o.save_genome.empty()) util::WriteJsonFile(o.save_genome, genome);

  v1::EvaluationTask task;
  *task.mutable_genome() = genome;
  v1::SimulationSettings overrides;
  if (!o.settings_file.empty()) overrides = util::ReadTextFile<v1::SimulationSettings>(o.settings_file);
  *task.mutable_settings() = sim::CompleteSimulationSettings(overrides);
  for (int leg : o.damage) {
    if (leg < 0 || leg > 5) throw std::runtime_error("--damage: leg " + std::to_string(leg) + " is not in 0..5");
    task.add_removed_legs(static_cast<std::uint32_t>(leg));
  }
  task.set_seed(o.seed);

  sim::StartStateCache cache;
  std::unique_ptr<eval::CsvTraceWriter> trace;
  if (!o.trace_file.empty()) trace = std::make_unique<eval::CsvTraceWriter>(o.trace_file);
  const v1::EvaluationResult result = eval::Evaluate(task, cache, trace.get());
  if (trace) trace->Close();
  std::cout << util::ToJson(result) << std::endl;
  return 0;
}

}  // namespace

void AddEvalCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand("eval", "Evaluate one genome on the hexapod and print the result as JSON");
  cmd->add_option("--encoding", options->encoding, genome::EncodingChoices())
      ->check(CLI::IsMember(genome::EncodingNames()));
  auto* genome = cmd->add_option("--genome", options->genome_file, "Genome as protobuf JSON")->check(CLI::ExistingFile);
  auto* random = cmd->add_flag("--random-genome", options->random_genome, "Draw a random initial genome");
  genome->excludes(random);
  cmd->add_option("--seed", options->seed, "Seed of the random genome and of ODE")->capture_default_str();
  cmd->add_option("--damage", options->damage, "Removed legs, e.g. 1,4")->delimiter(',');
  cmd->add_option("--trace", options->trace_file,
                  "Write the trace: one CSV row per control step (every body, joint and contact)");
  cmd->add_option("--settings", options->settings_file, "SimulationSettings overrides (protobuf text format)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--save-genome", options->save_genome, "Write the evaluated genome as JSON");
  cmd->callback([options, &exit_code, genome, random] {
    if (genome->count() == 0 && random->count() == 0)
      throw CLI::ValidationError("eval", "give --genome FILE or --random-genome");
    try {
      exit_code = RunEval(*options);
    } catch (const util::DiskFull& e) {  // not bad input: the same command succeeds once there is space
      spdlog::error("{}; no trace was left behind: free space and run the same command again", e.what());
      exit_code = 1;
    } catch (const std::exception& e) {
      spdlog::error("{}", e.what());
      exit_code = 2;
    }
  });
}

}  // namespace evosig::worker
