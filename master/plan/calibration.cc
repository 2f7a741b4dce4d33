#include "master/plan/calibration.h"

#include <ctime>

#include "common/eval/evaluate.h"
#include "common/genome/random_genome.h"
#include "common/random/rng.h"

namespace evosig {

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
Sample Measure(const v1::SimulationSettings& settings, StartStateCache& cache, double budget, Next next) {
  v1::EvaluationTask task;
  *task.mutable_settings() = settings;
  task.set_seed(1);
  double cpu = 0, steps = 0;
  std::uint64_t n = 0;
  while (n < 2 || cpu < budget) {
    *task.mutable_genome() = next(n);
    const double t0 = ThreadCpuSeconds();
    const auto result = Evaluate(task, cache);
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
  StartStateCache cache;
  cache.Get(settings, {});  // the settled start pose is computed once per run, not per evaluation
  std::vector<v1::EncodingCalibration> out;
  const double per_encoding = seconds / static_cast<double>(std::max<std::size_t>(encodings.size(), 1));
  for (const auto encoding : encodings) {
    v1::EncodingCalibration c;
    c.set_encoding(encoding);
    const auto found = champions.find(encoding);
    const bool with_champions = found != champions.end() && !found->second.empty();
    const double budget = with_champions ? per_encoding / 2 : per_encoding;
    Rng rng(0xca11b4a7e + static_cast<std::uint64_t>(encoding));
    const Sample random = Measure(settings, cache, budget, [&](std::uint64_t) { return RandomGenome(encoding, rng); });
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

double MillisecondsPerStep(const v1::EncodingCalibration& c) {
  if (c.champion_evaluations() > 0 && c.champion_steps() > 0) return c.champion_ms() / c.champion_steps();
  return c.random_steps() > 0 ? c.random_ms() / c.random_steps() : 0.0;
}

}  // namespace evosig
