// evosig-eval-bench: the cost of one evaluation per encoding on one core, and how much of it is ODE.
// Prints, per encoding: evaluations per second, milliseconds per evaluation, physics steps per
// evaluation, microseconds per physics step, and the share of time inside ODE (collision + step).
// With --genome-files, instead evaluates the given genomes (protobuf JSON) --repeat times each and
// prints {"evaluations": N, "ms_per_evaluation": X} (used by bench/original/compare.py --time).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "common/eval/evaluate.h"
#include "common/genome/encoding.h"
#include "common/genome/random_genome.h"
#include "common/sim/settings.h"
#include "common/util/proto_io.h"

namespace {

// Times only Evaluate() (genome files are read and the start pose settled before the clock starts).
int TimeGenomeFiles(const std::vector<std::string>& files, int repeat, const std::string& settings_file) {
  using namespace evosig;
  v1::SimulationSettings overrides;
  if (!settings_file.empty()) overrides = util::ReadTextFile<v1::SimulationSettings>(settings_file);
  const v1::SimulationSettings settings = sim::CompleteSimulationSettings(overrides);
  std::vector<v1::EvaluationTask> tasks;
  for (const auto& f : files) {
    v1::EvaluationTask task;
    *task.mutable_genome() = util::ReadJsonFile<v1::Genome>(f);
    *task.mutable_settings() = settings;
    task.set_seed(1);
    tasks.push_back(std::move(task));
  }
  sim::StartStateCache cache;
  cache.Get(settings, {});
  double seconds = 0;
  long evaluations = 0;
  for (const auto& task : tasks) {
    const auto start = std::chrono::steady_clock::now();
    for (int r = 0; r < repeat; ++r) eval::Evaluate(task, cache);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    evaluations += repeat;
  }
  std::printf("{\"evaluations\": %ld, \"ms_per_evaluation\": %.4f}\n", evaluations, 1e3 * seconds / evaluations);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace evosig;
  CLI::App app{"Per-encoding evaluation cost on one core"};
  int genomes = 40;
  std::uint64_t seed = 1;
  bool quick = false;
  app.add_option("--genomes", genomes, "Random genomes per encoding")->capture_default_str();
  app.add_option("--seed", seed, "Seed of the random genomes")->capture_default_str();
  app.add_flag("--quickstep", quick, "Use dWorldQuickStep instead of dWorldStep");
  std::vector<std::string> genome_files;
  int repeat = 1;
  std::string settings_file;
  app.add_option("--genome-files", genome_files, "Time these genomes (protobuf JSON) instead")
      ->check(CLI::ExistingFile);
  app.add_option("--repeat", repeat, "Evaluations of each genome file")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--settings", settings_file, "SimulationSettings text file for --genome-files")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  if (!genome_files.empty()) return TimeGenomeFiles(genome_files, repeat, settings_file);

  v1::SimulationSettings settings = sim::DefaultSimulationSettings();
  if (quick) settings.set_stepper(v1::STEPPER_QUICK_STEP);
  sim::StartStateCache cache;
  cache.Get(settings, {});  // the settled pose is computed once per worker, not per evaluation

  std::printf("stepper: %s, control step %.3f s, %d random genomes per encoding\n",
              quick ? "dWorldQuickStep" : "dWorldStep", settings.control_step(), genomes);
  std::printf("%-8s %10s %10s %10s %12s %10s %8s\n", "encoding", "evals/s", "ms/eval", "steps", "us/step", "ODE share",
              "dead");
  double total_ms = 0;
  int total = 0;
  for (auto encoding : genome::AllEncodings()) {
    random::Rng rng(seed);
    std::vector<v1::EvaluationTask> tasks;
    for (int i = 0; i < genomes; ++i) {
      v1::EvaluationTask task;
      *task.mutable_genome() = genome::RandomGenome(encoding, rng);
      *task.mutable_settings() = settings;
      task.set_seed(i);
      tasks.push_back(std::move(task));
    }
    sim::PhysicsTimers timers;
    std::uint64_t steps = 0;
    int dead = 0;
    const auto start = std::chrono::steady_clock::now();
    for (const auto& task : tasks) {
      const auto r = eval::Evaluate(task, cache, nullptr, &timers);
      steps += r.physics_steps();
      dead += r.dead();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double ode = timers.collision_seconds + timers.step_seconds;
    std::printf("%-8s %10.1f %10.2f %10.1f %12.1f %9.1f%% %8d\n", std::string(genome::EncodingName(encoding)).c_str(),
                genomes / seconds, 1e3 * seconds / genomes, double(steps) / genomes, 1e6 * seconds / steps,
                100.0 * ode / seconds, dead);
    total_ms += 1e3 * seconds;
    total += genomes;
  }
  // The authors' evaluation is timed against this one side by side by bench/original/compare.py --time.
  std::printf("all      %10.1f %10.2f\n", 1e3 * total / total_ms, total_ms / total);
  return 0;
}
