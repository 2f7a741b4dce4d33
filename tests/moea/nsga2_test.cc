#include "master/moea/nsga2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>

#include "common/genome/validate.h"
#include "common/util/contact_bits.h"
#include "master/hexapod/genome_variation.h"
#include "master/hexapod/hexapod_objectives.h"
#include "master/moea/benchmark_problems.h"
#include "master/moea/hypervolume.h"
#include "master/moea/real_vector_variation.h"

namespace evosig::moea {
namespace {

using RealNsga2 = Nsga2<std::vector<double>, std::vector<double>>;
using HexapodNsga2 = Nsga2<v1::Genome, v1::EvaluationResult>;

RealVariationSettings DebSettings(std::size_t variables) {
  RealVariationSettings s;
  s.crossover_probability = 0.9;
  s.crossover_eta = 20.0;
  s.crossover_gene_probability = 0.5;
  s.mutation_probability = 1.0 / static_cast<double>(variables);
  s.mutation_eta = 20.0;
  s.mutation_form = PolynomialForm::kBoundaryAware;
  return s;
}

RealNsga2 MakeZdt1(std::uint64_t seed) {
  return RealNsga2({100}, std::make_shared<RealVectorVariation>(30, DebSettings(30)),
                   std::make_shared<MinimisedObjectives>(2), random::Rng(seed));
}

void StepZdt1(RealNsga2& ea) {
  std::vector<std::vector<double>> outcomes;
  for (const auto& x : ea.Ask()) outcomes.push_back(Zdt1(x));
  ea.Tell(std::move(outcomes));
}

double FrontHypervolume(const RealNsga2& ea) {
  std::vector<std::vector<double>> front;
  for (const auto& i : ea.population())
    if (i.rank == 0) front.push_back(i.outcome);
  return Hypervolume(front, std::vector<double>{1.1, 1.1});
}

// A made-up but deterministic stand-in for the simulator: distance and angle from the genome,
// a 2004-bit gait whose bits depend on the genome, death for some genomes.
v1::EvaluationResult FakeEvaluate(const v1::Genome& genome, std::uint64_t task_id) {
  std::vector<double> v;
  if (genome.encoding() == v1::ENCODING_DIRECT) {
    v.assign(genome.direct_genes().begin(), genome.direct_genes().end());
  } else {
    for (const auto& c : genome.cppn().connections()) v.push_back((c.weight() + 2.0) / 4.0);
    v.push_back(0.1 * genome.cppn().neurons_size());
  }
  double sum = 0.0;
  for (double g : v) sum += g;
  v1::EvaluationResult r;
  r.set_task_id(task_id);
  r.set_x(v[0] - 0.5);
  r.set_y(3.0 * sum / static_cast<double>(v.size()));
  r.set_angle_degrees(std::atan2(-r.x(), r.y()) * 180.0 / std::numbers::pi);
  r.set_dead(v[1] < 0.05);
  std::string bits(util::PackedBytes(2004), '\0');
  for (std::size_t k = 0; k < 2004; ++k)
    if (v[k % v.size()] > static_cast<double>(k % 97) / 97.0) util::SetBit(bits, k);
  r.set_contacts(bits);
  return r;
}

HexapodNsga2 MakeHexapod(v1::Encoding encoding, std::uint64_t seed) {
  return HexapodNsga2({100}, std::make_shared<hexapod::GenomeVariation>(encoding, hexapod::GenomeVariationSettings{}),
                      std::make_shared<hexapod::HexapodObjectiveFunction>(), random::Rng(seed));
}

std::vector<v1::EvaluationResult> EvaluateBatch(const std::vector<v1::Genome>& batch, std::uint64_t& next_id) {
  std::vector<v1::EvaluationResult> results;
  for (const auto& g : batch) results.push_back(FakeEvaluate(g, next_id++));
  return results;
}

TEST(Nsga2, AskTellProtocol) {
  RealNsga2 ea = MakeZdt1(1);
  EXPECT_THROW(ea.Tell({}), std::logic_error);
  const auto first = ea.Ask();
  ASSERT_EQ(first.size(), 100u);
  EXPECT_EQ(ea.Ask(), first);  // asking again returns the outstanding batch
  EXPECT_THROW(ea.Tell(std::vector<std::vector<double>>(99, {0.5, 0.5})), std::invalid_argument);
  EXPECT_TRUE(ea.population().empty());  // a rejected Tell changes nothing
  StepZdt1(ea);
  EXPECT_EQ(ea.generation(), 0u);
  EXPECT_EQ(ea.population().size(), 100u);
  EXPECT_TRUE(ea.pending().empty());
  EXPECT_THROW(ea.Tell(std::vector<std::vector<double>>(100, {0.5, 0.5})), std::logic_error);
  const auto children = ea.Ask();
  EXPECT_EQ(children.size(), 100u);
  EXPECT_NE(children, first);
  StepZdt1(ea);
  EXPECT_EQ(ea.generation(), 1u);
}

TEST(Nsga2, RejectsBadSettings) {
  auto variation = std::make_shared<RealVectorVariation>(3, RealVariationSettings{});
  auto objectives = std::make_shared<MinimisedObjectives>(2);
  EXPECT_THROW(RealNsga2({10}, variation, objectives, random::Rng(1)), std::invalid_argument);
  EXPECT_THROW(RealNsga2({0}, variation, objectives, random::Rng(1)), std::invalid_argument);
  EXPECT_THROW(RealNsga2({8}, variation, objectives, random::Rng(1), std::vector<std::vector<double>>(4, {0, 0, 0})),
               std::invalid_argument);
}

TEST(Nsga2, NonFiniteObjectivesAreRejected) {
  RealNsga2 ea = MakeZdt1(1);
  ea.Ask();
  std::vector<std::vector<double>> outcomes(100, {0.5, 0.5});
  outcomes[7][1] = std::nan("");
  EXPECT_THROW(ea.Tell(outcomes), std::invalid_argument);
  EXPECT_EQ(ea.pending().size(), 100u);
}

TEST(Nsga2, GivenInitialPopulationComesFirst) {
  std::vector<std::vector<double>> initial(8, std::vector<double>(3, 0.25));
  initial[3][0] = 0.75;
  RealNsga2 ea({8}, std::make_shared<RealVectorVariation>(3, RealVariationSettings{}),
               std::make_shared<MinimisedObjectives>(2), random::Rng(1), initial);
  EXPECT_EQ(ea.Ask(), initial);
}

TEST(Nsga2, SameSeedGivesBitIdenticalPopulations) {
  auto run = [](std::uint64_t seed) {
    RealNsga2 ea = MakeZdt1(seed);
    for (int g = 0; g <= 30; ++g) StepZdt1(ea);
    std::vector<double> flat;
    for (const auto& i : ea.population()) {
      flat.insert(flat.end(), i.genome.begin(), i.genome.end());
      flat.insert(flat.end(), i.objectives.begin(), i.objectives.end());
      flat.push_back(i.crowding);
    }
    return flat;
  };
  const auto a = run(5);
  EXPECT_EQ(a, run(5));
  EXPECT_NE(a, run(6));
}

TEST(Nsga2, RestoredStateContinuesIdentically) {
  RealNsga2 original = MakeZdt1(9);
  for (int g = 0; g <= 10; ++g) StepZdt1(original);
  RealNsga2 restored = RealNsga2::Restore({100}, std::make_shared<RealVectorVariation>(30, DebSettings(30)),
                                          std::make_shared<MinimisedObjectives>(2), original.State());
  // Also mid-generation: the outstanding batch survives the round trip.
  const auto batch = original.Ask();
  RealNsga2 restored_mid = RealNsga2::Restore({100}, std::make_shared<RealVectorVariation>(30, DebSettings(30)),
                                              std::make_shared<MinimisedObjectives>(2), original.State());
  EXPECT_EQ(restored_mid.Ask(), batch);
  EXPECT_EQ(restored.Ask(), batch);
  for (int g = 0; g < 10; ++g) {
    StepZdt1(original);
    StepZdt1(restored);
    StepZdt1(restored_mid);
  }
  ASSERT_EQ(original.generation(), 20u);
  EXPECT_EQ(restored.generation(), original.generation());
  EXPECT_EQ(restored.rng().state(), original.rng().state());
  EXPECT_EQ(restored_mid.rng().state(), original.rng().state());
  for (std::size_t i = 0; i < 100; ++i) {
    ASSERT_EQ(restored.population()[i].genome, original.population()[i].genome);
    ASSERT_EQ(restored.population()[i].crowding, original.population()[i].crowding);
    ASSERT_EQ(restored_mid.population()[i].genome, original.population()[i].genome);
  }
}

TEST(Nsga2, Zdt1ReachesNearOptimalHypervolume) {
  // Optimum for reference (1.1, 1.1): 0.1 + 2/3 + 0.11 = 0.8767 (hypervolume_test.cc); 100
  // points can get within about 0.007 of it.
  const double optimum = 0.1 + 2.0 / 3.0 + 0.11;
  RealNsga2 ea = MakeZdt1(3);
  double after_10 = 0.0;
  for (int g = 0; g <= 250; ++g) {
    StepZdt1(ea);
    if (g == 10) after_10 = FrontHypervolume(ea);
  }
  const double hv = FrontHypervolume(ea);
  EXPECT_GT(hv, 0.865);
  EXPECT_LT(hv, optimum);
  EXPECT_LT(after_10, 0.8);  // the progress is the algorithm's, not the starting point's
}

TEST(Nsga2, HexapodGenerationRanksTheMergedPopulation) {
  HexapodNsga2 ea = MakeHexapod(v1::ENCODING_DIRECT, 4);
  std::uint64_t next_id = 0;
  {
    auto results = EvaluateBatch(ea.Ask(), next_id);
    std::vector<const v1::EvaluationResult*> pointers;
    for (const auto& r : results) pointers.push_back(&r);
    const auto expected = hexapod::HexapodObjectives(pointers, {});  // N = 100 for the initial population
    ea.Tell(results);
    for (const auto& i : ea.population()) ASSERT_EQ(i.objectives, expected[i.outcome.task_id()]);
  }
  for (int generation = 0; generation < 5; ++generation) {
    std::vector<v1::EvaluationResult> merged;
    for (const auto& p : ea.population()) merged.push_back(p.outcome);
    const auto children = EvaluateBatch(ea.Ask(), next_id);
    merged.insert(merged.end(), children.begin(), children.end());
    ea.Tell(children);

    std::vector<const v1::EvaluationResult*> pointers;
    for (const auto& r : merged) pointers.push_back(&r);
    const auto objectives = hexapod::HexapodObjectives(pointers, {});  // obj2 over the merged 200
    const Ranking ranking = RankAndSelect(objectives, 100);
    ASSERT_EQ(ea.population().size(), 100u);
    for (std::size_t k = 0; k < 100; ++k) {
      const std::size_t m = ranking.survivors[k];
      const auto& survivor = ea.population()[k];
      ASSERT_EQ(survivor.outcome.task_id(), merged[m].task_id());
      ASSERT_EQ(survivor.objectives, objectives[m]);
      ASSERT_EQ(survivor.rank, ranking.rank[m]);
      ASSERT_EQ(survivor.crowding, ranking.crowding[m]);
    }
  }
}

TEST(Nsga2, HexapodRunsKeepGenomesValidAndTheBestDistance) {
  for (v1::Encoding encoding : {v1::ENCODING_DIRECT, v1::ENCODING_SUPG}) {
    HexapodNsga2 ea = MakeHexapod(encoding, 8);
    std::uint64_t next_id = 0;
    double best = -1e300;
    for (int g = 0; g <= 40; ++g) {
      for (const auto& genome : ea.Ask()) ASSERT_NO_THROW(genome::ValidateGenome(genome));
      ea.Tell(EvaluateBatch(ea.Ask(), next_id));
      double generation_best = -1e300;
      for (const auto& i : ea.population()) generation_best = std::max(generation_best, i.objectives[0]);
      ASSERT_GE(generation_best, best) << "the best obj0 is a front boundary and must survive";
      best = generation_best;
    }
    EXPECT_GT(best, -25.0);
  }
}

}  // namespace
}  // namespace evosig::moea
