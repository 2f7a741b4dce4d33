// One NSGA-II generation at the paper's size: 100 parents + 100 children, 3 objectives, 2004-bit
// gaits. Each step is timed on its own (obj2, the objectives, sorting, crowding, survival,
// parent selection, variation) and then a whole Ask + Tell with ready-made evaluation results.
#include <benchmark/benchmark.h>

#include <memory>
#include <numeric>

#include "common/genome/random_genome.h"
#include "common/util/contact_bits.h"
#include "master/hexapod/genome_variation.h"
#include "master/hexapod/hexapod_objectives.h"
#include "master/moea/crowding.h"
#include "master/moea/environmental_selection.h"
#include "master/moea/non_dominated_sort.h"
#include "master/moea/nsga2.h"
#include "master/moea/tournament.h"

namespace evosig {
namespace {

// One generation's parts, from both rooms: the algorithm's and the hexapod problem's.
using namespace moea;     // NOLINT(google-build-using-namespace)
using namespace hexapod;  // NOLINT(google-build-using-namespace)

constexpr std::size_t kParents = 100;
constexpr std::size_t kMerged = 200;
constexpr std::size_t kGaitBits = 334 * 6;

// A living individual a few metres from the start with a random gait.
v1::EvaluationResult RandomResult(random::Rng& rng) {
  v1::EvaluationResult r;
  r.set_x(rng.Uniform(-0.5, 0.5));
  r.set_y(rng.Uniform(0.0, 3.0));
  r.set_angle_degrees(rng.Uniform(-20.0, 20.0));
  r.set_dead(rng.Bernoulli(0.05));
  std::string bits(util::PackedBytes(kGaitBits), '\0');
  for (std::size_t k = 0; k < kGaitBits; ++k)
    if (rng.Bernoulli(0.5)) util::SetBit(bits, k);
  r.set_contacts(std::move(bits));
  return r;
}

struct Merged {
  std::vector<v1::EvaluationResult> results;
  std::vector<const v1::EvaluationResult*> pointers;
  std::vector<Objectives> objectives;
};

const Merged& MergedPopulation() {
  static const Merged merged = [] {
    Merged m;
    random::Rng rng(1);
    for (std::size_t i = 0; i < kMerged; ++i) m.results.push_back(RandomResult(rng));
    for (const auto& r : m.results) m.pointers.push_back(&r);
    m.objectives = HexapodObjectives(m.pointers, {});
    return m;
  }();
  return merged;
}

// CPPN genomes of a realistic size: 200 mutations away from the initial genome.
std::vector<v1::Genome> EvolvedCppns(v1::Encoding encoding) {
  random::Rng rng(2);
  std::vector<v1::Genome> genomes;
  for (std::size_t i = 0; i < kParents; ++i) {
    v1::Genome g = genome::RandomGenome(encoding, rng);
    for (int m = 0; m < 200; ++m) MutateCppn(g, {}, 1.0, rng);
    genomes.push_back(std::move(g));
  }
  return genomes;
}

void BM_Obj2BehaviouralDiversity(benchmark::State& state) {
  const Merged& m = MergedPopulation();
  for (auto _ : state) benchmark::DoNotOptimize(BehaviouralDiversity(m.pointers));
}
BENCHMARK(BM_Obj2BehaviouralDiversity)->Unit(benchmark::kMicrosecond);

void BM_AllObjectives(benchmark::State& state) {
  const Merged& m = MergedPopulation();
  for (auto _ : state) benchmark::DoNotOptimize(HexapodObjectives(m.pointers, {}));
}
BENCHMARK(BM_AllObjectives)->Unit(benchmark::kMicrosecond);

void BM_NonDominatedSort(benchmark::State& state) {
  const Merged& m = MergedPopulation();
  for (auto _ : state) benchmark::DoNotOptimize(NonDominatedFronts(m.objectives));
}
BENCHMARK(BM_NonDominatedSort)->Unit(benchmark::kMicrosecond);

void BM_CrowdingAllFronts(benchmark::State& state) {
  const Merged& m = MergedPopulation();
  const auto fronts = NonDominatedFronts(m.objectives);
  for (auto _ : state)
    for (const auto& front : fronts) benchmark::DoNotOptimize(CrowdingDistances(m.objectives, front));
  state.counters["fronts"] = static_cast<double>(fronts.size());
}
BENCHMARK(BM_CrowdingAllFronts)->Unit(benchmark::kMicrosecond);

void BM_RankAndSelect(benchmark::State& state) {  // sorting + crowding + truncation
  const Merged& m = MergedPopulation();
  for (auto _ : state) benchmark::DoNotOptimize(RankAndSelect(m.objectives, kParents));
}
BENCHMARK(BM_RankAndSelect)->Unit(benchmark::kMicrosecond);

void BM_TournamentSelection(benchmark::State& state) {
  const Merged& m = MergedPopulation();
  const Ranking ranking = RankAndSelect(m.objectives, kParents);
  std::vector<Objectives> parents;
  std::vector<double> crowding;
  for (std::size_t i : ranking.survivors) {
    parents.push_back(m.objectives[i]);
    crowding.push_back(ranking.crowding[i]);
  }
  random::Rng rng(3);
  for (auto _ : state) benchmark::DoNotOptimize(SelectMatingPairs(parents, crowding, rng));
}
BENCHMARK(BM_TournamentSelection)->Unit(benchmark::kMicrosecond);

// 50 crossovers into 100 children, then 100 mutations.
void Variation(benchmark::State& state, const std::vector<v1::Genome>& parents) {
  const GenomeVariationSettings settings;
  random::Rng rng(4);
  for (auto _ : state) {
    std::vector<v1::Genome> children;
    children.reserve(kParents);
    for (std::size_t i = 0; i < kParents; i += 2) {
      auto pair = CrossGenomes(parents[i], parents[i + 1], settings, rng);
      children.push_back(std::move(pair.first));
      children.push_back(std::move(pair.second));
    }
    for (auto& c : children) MutateGenome(c, settings, 1.0, rng);
    benchmark::DoNotOptimize(children.data());
  }
}

void BM_VariationDirect(benchmark::State& state) {
  random::Rng rng(5);
  std::vector<v1::Genome> parents;
  for (std::size_t i = 0; i < kParents; ++i) parents.push_back(genome::RandomGenome(v1::ENCODING_DIRECT, rng));
  Variation(state, parents);
}
BENCHMARK(BM_VariationDirect)->Unit(benchmark::kMicrosecond);

void BM_VariationCppn(benchmark::State& state) {
  const auto parents = EvolvedCppns(v1::ENCODING_SUPG);
  std::size_t connections = 0;
  for (const auto& g : parents) connections += static_cast<std::size_t>(g.cppn().connections_size());
  Variation(state, parents);
  state.counters["mean_connections"] = static_cast<double>(connections) / kParents;
}
BENCHMARK(BM_VariationCppn)->Unit(benchmark::kMicrosecond);

// A whole generation without the simulator: Ask (selection + variation) and Tell (objectives on
// the merged 200, ranking, survival) with ready-made results.
void BM_WholeGenerationCppn(benchmark::State& state) {
  using Ea = Nsga2<v1::Genome, v1::EvaluationResult>;
  random::Rng rng(6);
  std::vector<v1::EvaluationResult> results;
  for (std::size_t i = 0; i < kParents; ++i) results.push_back(RandomResult(rng));
  Ea ea({kParents}, std::make_shared<GenomeVariation>(v1::ENCODING_SUPG, GenomeVariationSettings{}),
        std::make_shared<HexapodObjectiveFunction>(), random::Rng(7), EvolvedCppns(v1::ENCODING_SUPG));
  ea.Ask();
  ea.Tell(results);
  for (auto _ : state) {
    ea.Ask();
    ea.Tell(results);
  }
}
BENCHMARK(BM_WholeGenerationCppn)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace evosig

BENCHMARK_MAIN();
