#include "master/plan/calibration.h"

#include <algorithm>
#include <ctime>

#include "common/eval/evaluate.h"
#include "common/genome/random_genome.h"
#include "common/random/rng.h"

namespace evosig::plan {

namespace {

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Sample {
  std::uint64_t evaluations = 0;
  double ms = 0, steps = 0;  // per evaluation
};

// Evaluates genomes from `next` until `budget` CPU seconds are spent (at least twice).
template <typename Next>
Sample Measure(const v1::SimulationSettings& settings, sim::StartStateCache& cache, double budget, Next next) {
  v1::EvaluationTask task;
  *task.mutable_settings() = settings;
  task.set_seed(1);
  double cpu = 0, steps = 0;
  std::uint64_t n = 0;
  // One evaluation first, not counted: the first of a kind pays for cold caches and allocations.
  *task.mutable_genome() = next(0);
  eval::Evaluate(task, cache);
  while (n < 2 || cpu < budget) {
    *task.mutable_genome() = next(n);
    const double t0 = ThreadCpuSeconds();
    const auto result = eval::Evaluate(task, cache);
    cpu += ThreadCpuSeconds() - t0;
    steps += result.physics_steps();
    ++n;
  }
  return {n, 1000.0 * cpu / static_cast<double>(n), steps / static_cast<double>(n)};
}

}  // namespace

std::vector<v1::EncodingCalibration> Calibrate(const v1::SimulationSettings& settings,
                                               const std::vector<v1::Encoding>& encodings, double seconds,
                                               const std::map<v1::Encoding, std::vector<v1::Genome>>& champions) {
  sim::StartStateCache cache;
  cache.Get(settings, {});  // the settled start pose is computed once per run, not per evaluation
  std::vector<v1::EncodingCalibration> out;
  const double per_encoding = seconds / static_cast<double>(std::max<std::size_t>(encodings.size(), 1));
  for (const auto encoding : encodings) {
    v1::EncodingCalibration c;
    c.set_encoding(encoding);
    const auto found = champions.find(encoding);
    const bool with_champions = found != champions.end() && !found->second.empty();
    const double budget = with_champions ? per_encoding / 2 : per_encoding;
    random::Rng rng(0xca11b4a7e + static_cast<std::uint64_t>(encoding));
    const Sample random =
        Measure(settings, cache, budget, [&](std::uint64_t) { return genome::RandomGenome(encoding, rng); });
    c.set_random_evaluations(random.evaluations);
    c.set_random_ms(random.ms);
    c.set_random_steps(random.steps);
    if (with_champions) {
      const auto& genomes = found->second;
      const Sample evolved =
          Measure(settings, cache, budget, [&](std::uint64_t n) { return genomes[n % genomes.size()]; });
      c.set_champion_evaluations(evolved.evaluations);
      c.set_champion_ms(evolved.ms);
      c.set_champion_steps(evolved.steps);
    }
    out.push_back(c);
  }
  return out;
}

std::vector<v1::ScenarioCalibration> CalibrateScenarios(const v1::SimulationSettings& settings,
                                                        const std::vector<v1::Encoding>& encodings,
                                                        const std::vector<std::vector<std::uint32_t>>& scenarios,
                                                        double seconds) {
  std::vector<v1::ScenarioCalibration> out;
  if (encodings.empty()) return out;
  sim::StartStateCache cache;
  const double per_scenario = seconds / static_cast<double>(std::max<std::size_t>(scenarios.size(), 1));
  for (const auto& legs : scenarios) {
    v1::ScenarioCalibration c;
    for (auto leg : legs) c.add_removed_legs(leg);
    v1::EvaluationTask intact, damaged;
    *intact.mutable_settings() = settings;
    intact.set_seed(1);
    damaged = intact;
    for (auto leg : legs) damaged.add_removed_legs(leg);
    random::Rng rng(0x5ce7a210 + legs.size());
    // Settles both start poses and warms the caches, not counted.
    *intact.mutable_genome() = *damaged.mutable_genome() = genome::RandomGenome(encodings[0], rng);
    eval::Evaluate(intact, cache);
    eval::Evaluate(damaged, cache);
    double cpu[2] = {0, 0}, steps[2] = {0, 0};
    std::uint64_t n = 0;
    while (n < 4 || cpu[0] + cpu[1] < per_scenario) {
      const v1::Genome genome = genome::RandomGenome(encodings[n % encodings.size()], rng);
      v1::EvaluationTask* robots[2] = {&intact, &damaged};
      for (int r = 0; r < 2; ++r) {  // in turn, so a change of the machine's speed hits both alike
        *robots[r]->mutable_genome() = genome;
        const double t0 = ThreadCpuSeconds();
        const auto result = eval::Evaluate(*robots[r], cache);
        cpu[r] += ThreadCpuSeconds() - t0;
        steps[r] += result.physics_steps();
      }
      ++n;
    }
    c.set_evaluations(n);
    c.set_step_ratio(steps[0] > 0 && steps[1] > 0 && cpu[0] > 0 ? (cpu[1] / steps[1]) / (cpu[0] / steps[0]) : 1.0);
    out.push_back(c);
  }
  return out;
}

double MillisecondsPerStep(const v1::EncodingCalibration& c) {
  if (c.champion_evaluations() > 0 && c.champion_steps() > 0) return c.champion_ms() / c.champion_steps();
  return c.random_steps() > 0 ? c.random_ms() / c.random_steps() : 0.0;
}

}  // namespace evosig::plan
