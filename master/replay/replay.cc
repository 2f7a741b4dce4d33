#include "master/replay/replay.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "common/eval/surrogate.h"
#include "common/eval/trace_csv.h"
#include "common/genome/encoding.h"
#include "common/util/proto_io.h"
#include "master/config/config.h"
#include "master/config/context.h"
#include "master/jobs/evaluation_task.h"
#include "master/jobs/evolution_job.h"
#include "master/jobs/recovery_job.h"
#include "master/jobs/signature_job.h"

namespace evosig::replay {
namespace {

namespace fs = std::filesystem;

// The complete lines of a table (a part file being appended to may end in a partial one).
std::vector<std::string> CompleteLines(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidReplayTarget("cannot read " + path.string());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    lines.push_back(text.substr(start, end - start));
  return lines;
}

std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t at; (at = line.find(',', start)) != std::string::npos; start = at + 1)
    fields.push_back(line.substr(start, at - start));
  fields.push_back(line.substr(start));
  return fields;
}

fs::path Required(const fs::path& path, const std::string& what) {
  if (!fs::exists(path)) throw InvalidReplayTarget(fmt::format("{}: {} does not exist", what, path.string()));
  return path;
}

std::string RunLabel(const ReplayTarget& t) {
  return fmt::format("{}_{}", genome::EncodingName(t.encoding), config::ReplicateLabel(t.replicate));
}

void CheckRun(const config::ExperimentContext& c, const ReplayTarget& t) {
  bool encoding_in_run = false;
  for (int e : c.config.encodings()) encoding_in_run |= e == t.encoding;
  if (!encoding_in_run)
    throw InvalidReplayTarget(fmt::format("the run has no encoding {}", genome::EncodingName(t.encoding)));
  if (t.replicate >= c.config.replicates())
    throw InvalidReplayTarget(
        fmt::format("the run has replicates 0..{}, not {}", c.config.replicates() - 1, t.replicate));
}

// The champion's genome and stored result (written when its evolution finished).
std::pair<v1::Genome, v1::EvaluationResult> Champion(const config::ExperimentContext& c, const ReplayTarget& t) {
  const fs::path stem = c.results_dir / "champions" / RunLabel(t);
  const std::string what =
      fmt::format("the champion of {} {}", genome::EncodingName(t.encoding), config::ReplicateLabel(t.replicate));
  return {util::ReadJsonFile<v1::Genome>(Required(stem.string() + ".genome.json", what + " (evolution not finished?)")),
          util::ReadJsonFile<v1::EvaluationResult>(Required(stem.string() + ".result.json", what))};
}

void PlanChampion(const config::ExperimentContext& c, const ReplayTarget& t, ReplayPlan& plan) {
  auto [genome, result] = Champion(c, t);
  plan.description =
      fmt::format("the champion of {} {}", genome::EncodingName(t.encoding), config::ReplicateLabel(t.replicate));
  plan.task = jobs::MakeEvaluationTask({genome, {}}, c.config.simulation(), result.seed());
  plan.row_file = c.parts_dir / fmt::format("champion_{}.csv", RunLabel(t));
  const auto lines = CompleteLines(Required(plan.row_file, plan.description));
  if (lines.size() != 1) throw InvalidReplayTarget(plan.row_file.string() + " does not hold exactly one row");
  plan.stored_row = lines[0];
  plan.row_of = [t, g = genome](const v1::EvaluationResult& r) {
    return jobs::ChampionRow(t.encoding, t.replicate, r, g);
  };
  plan.result_file = c.results_dir / "champions" / (RunLabel(t) + ".result.json");
  plan.stored_result = std::move(result);
}

void PlanMutant(std::shared_ptr<const config::ExperimentContext> c, const ReplayTarget& t, ReplayPlan& plan) {
  char* end = nullptr;
  const double k = std::strtod(t.intensity.c_str(), &end);
  if (t.intensity.empty() || *end != '\0')
    throw InvalidReplayTarget(fmt::format("intensity 'k={}' is not a number", t.intensity));
  const auto& intensities = c->config.signature().intensities();
  int k_index = -1;
  for (int i = 0; i < intensities.size(); ++i)
    if (intensities[i] == k) k_index = i;
  if (k_index < 0) throw InvalidReplayTarget(fmt::format("the run's signature has no intensity k = {}", t.intensity));
  if (t.mutant >= c->config.signature().mutants())
    throw InvalidReplayTarget(fmt::format("the signature has mutants 0..{} per intensity, not {}",
                                          c->config.signature().mutants() - 1, t.mutant));
  auto [champion, champion_result] = Champion(*c, t);
  // The job regenerates its mutants from its own seed, exactly as the run did.
  const auto job = std::make_shared<const jobs::SignatureJob>(c, t.encoding, t.replicate, champion, champion_result);
  const std::size_t position = static_cast<std::size_t>(k_index) * c->config.signature().mutants() + t.mutant;
  plan.description = fmt::format("mutant {} at k = {} of the champion of {} {}", t.mutant, t.intensity,
                                 genome::EncodingName(t.encoding), config::ReplicateLabel(t.replicate));
  // batch_number() is not const; a signature job has one batch, number 0.
  plan.task = jobs::MakeEvaluationTask({job->Mutants()[position], {}}, c->config.simulation(),
                                       jobs::TaskSeed(c->config.seed(), job->key(), 0, position));
  plan.row_file = c->parts_dir / fmt::format("signature_{}.csv", RunLabel(t));
  for (const auto& line : CompleteLines(Required(plan.row_file, plan.description + " (signature not finished?)"))) {
    const auto f = Fields(line);
    if (f.size() > 3 && std::strtod(f[2].c_str(), nullptr) == k && f[3] == std::to_string(t.mutant))
      plan.stored_row = line;
  }
  if (plan.stored_row.empty()) throw InvalidReplayTarget(plan.row_file.string() + " has no row of " + plan.description);
  plan.row_of = [job, position, t](const v1::EvaluationResult& r) { return job->Row(position, t.mutant, r); };
}

void PlanRecoveryBest(const config::ExperimentContext& c, const ReplayTarget& t, ReplayPlan& plan) {
  const auto& recovery = c.config.recovery();
  if (t.scenario > static_cast<std::uint32_t>(recovery.scenarios_size()))
    throw InvalidReplayTarget(
        fmt::format("the run has recovery scenarios 1..{}, not {}", recovery.scenarios_size(), t.scenario));
  const std::string label = fmt::format("{}_s{}", RunLabel(t), t.scenario);
  plan.description = fmt::format("the best individual of recovery scenario {} of {} {}", t.scenario,
                                 genome::EncodingName(t.encoding), config::ReplicateLabel(t.replicate));
  plan.row_file = c.parts_dir / fmt::format("recovery_{}.csv", label);
  const auto lines = CompleteLines(Required(plan.row_file, plan.description));
  const std::string last_generation = std::to_string(recovery.generations());
  for (const auto& line : lines) {
    const auto f = Fields(line);
    if (f.size() > 3 && f[3] == last_generation) plan.stored_row = line;
  }
  if (plan.stored_row.empty())
    throw InvalidReplayTarget(fmt::format("{}: recovery scenario {} has not reached its last generation {}",
                                          plan.row_file.string(), t.scenario, last_generation));
  const fs::path stem = c.results_dir / "recovery" / (label + ".best");
  if (!fs::exists(stem.string() + ".genome.json"))
    throw InvalidReplayTarget(
        fmt::format("{}: no individual recovered (best displacement 0), so none is stored", plan.description));
  const auto genome = util::ReadJsonFile<v1::Genome>(stem.string() + ".genome.json");
  plan.result_file = stem.string() + ".result.json";
  plan.stored_result = util::ReadJsonFile<v1::EvaluationResult>(Required(plan.result_file, plan.description).string());
  const auto& legs = recovery.scenarios(static_cast<int>(t.scenario) - 1).removed_legs();
  plan.task =
      jobs::MakeEvaluationTask({genome, {legs.begin(), legs.end()}}, c.config.simulation(), plan.stored_result->seed());
  const double intact = Champion(c, t).second.forward_displacement();
  plan.row_of = [t, intact, generations = recovery.generations()](const v1::EvaluationResult& r) {
    return jobs::RecoveryRow(t.encoding, t.replicate, static_cast<int>(t.scenario) - 1, generations,
                             r.forward_displacement(), intact);
  };
}

std::string Legs(const v1::EvaluationTask& task) {
  if (task.removed_legs().empty()) return "intact";
  std::string legs = "legs";
  for (auto leg : task.removed_legs()) legs += fmt::format("{}{}", legs.size() > 4 ? "," : " ", leg);
  return legs + " removed";
}

}  // namespace

ReplayPlan PlanReplay(const fs::path& run_dir, const ReplayTarget& target, const GenomeFileTask& genome_file_task) {
  const fs::path config_file = run_dir / "config.textproto";
  if (!fs::exists(config_file))
    throw InvalidReplayTarget(fmt::format("{} is not a run directory: it has no config.textproto", run_dir.string()));
  auto context =
      std::make_shared<const config::ExperimentContext>(config::LoadConfigFile(config_file.string()), run_dir);
  ReplayPlan plan;
  plan.surrogate = context->config.surrogate();
  if (target.kind == ReplayTarget::Kind::kGenomeFile) {
    plan.description = "the genome " + target.genome_file;
    plan.task =
        jobs::MakeEvaluationTask({util::ReadJsonFile<v1::Genome>(target.genome_file), genome_file_task.removed_legs},
                                 context->config.simulation(), genome_file_task.seed);
    return plan;
  }
  CheckRun(*context, target);
  switch (target.kind) {
    case ReplayTarget::Kind::kChampion:
      PlanChampion(*context, target, plan);
      break;
    case ReplayTarget::Kind::kMutant:
      PlanMutant(context, target, plan);
      break;
    case ReplayTarget::Kind::kRecoveryBest:
      PlanRecoveryBest(*context, target, plan);
      break;
    case ReplayTarget::Kind::kGenomeFile:
      break;
  }
  return plan;
}

ReplayOutcome RunReplay(const ReplayPlan& plan, eval::TraceSink* trace) {
  sim::StartStateCache cache;
  ReplayOutcome outcome;
  outcome.result = plan.surrogate ? eval::SurrogateEvaluate(plan.task, trace) : eval::Evaluate(plan.task, cache, trace);
  if (plan.row_of) {
    outcome.replayed_row = plan.row_of(outcome.result);
    outcome.row_matches = outcome.replayed_row == plan.stored_row;
  }
  if (plan.stored_result) {
    // Stored results carry no task id (ids differ between runs); everything else must be equal.
    v1::EvaluationResult replayed = outcome.result;
    replayed.clear_task_id();
    outcome.result_matches = replayed.SerializeAsString() == plan.stored_result->SerializeAsString();
  }
  return outcome;
}

int ReplayCommand(const fs::path& run_dir, const std::string& what, const ReplayOptions& options) {
  ReplayPlan plan;
  ReplayTarget target;
  try {
    target = ParseReplayTarget(what);
    plan = PlanReplay(run_dir, target, options.genome_file_task);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  const std::string name = ReplayName(target);
  const fs::path trace_file =
      options.trace_file.empty() ? run_dir / "replays" / (name + ".trace.csv") : fs::path(options.trace_file);
  const fs::path result_file =
      options.result_file.empty() ? run_dir / "replays" / (name + ".result.json") : fs::path(options.result_file);
  for (const auto& file : {trace_file, result_file})
    if (file.has_parent_path()) fs::create_directories(file.parent_path());
  eval::CsvTraceWriter trace(trace_file.string());
  const ReplayOutcome outcome = RunReplay(plan, &trace);
  trace.Close();
  util::WriteJsonFile(result_file.string(), outcome.result);

  std::printf("replayed %s (seed %llu, %s)%s\n", plan.description.c_str(),
              static_cast<unsigned long long>(plan.task.seed()), Legs(plan.task).c_str(),
              plan.surrogate ? " with the SURROGATE evaluation, as the run was made (not physics)" : "");
  std::printf("  displacement %.6g m, angle %.4g deg, %s\n", outcome.result.forward_displacement(),
              outcome.result.angle_degrees(),
              outcome.result.dead() ? ("dead: " + outcome.result.death_detail()).c_str() : "alive");
  if (plan.row_of) {
    std::printf("  stored row   (%s): %s\n", plan.row_file.string().c_str(), plan.stored_row.c_str());
    std::printf("  replayed row: %s\n", outcome.replayed_row.c_str());
  }
  if (plan.stored_result)
    std::printf("  stored result (%s): %s\n", plan.result_file.string().c_str(),
                outcome.result_matches ? "identical" : "DIFFERS");
  std::printf("  trace: %s\n  result: %s\n", trace_file.string().c_str(), result_file.string().c_str());
  if (!outcome.row_matches || !outcome.result_matches) {
    spdlog::error("the replay of {} differs from what the run stored", plan.description);
    return 1;
  }
  if (plan.row_of) std::printf("identical to the stored row\n");
  return 0;
}

}  // namespace evosig::replay
