// evosig-nsga2-bench: runs the project's NSGA-II on a standard real-coded problem and prints the
// final non-dominated front (minimised objectives, one point per line) and its hypervolume for the
// reference point 1.1 on every objective. Validates the algorithm against a reference NSGA-II
// (tests/moea/deap_reference.py); see docs/evolution.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <vector>

#include "master/moea/benchmark_problems.h"
#include "master/moea/hypervolume.h"
#include "master/moea/nsga2.h"
#include "master/moea/real_vector_variation.h"

namespace {

using evosig::moea::BenchmarkProblem;

int Run(const BenchmarkProblem& problem, std::size_t population, std::size_t generations, std::uint64_t seed,
        const evosig::moea::RealVariationSettings& variation_settings) {
  namespace ev = evosig::moea;
  auto variation = std::make_shared<ev::RealVectorVariation>(problem.variables, variation_settings);
  auto objectives = std::make_shared<ev::MinimisedObjectives>(problem.objectives);
  ev::Nsga2<std::vector<double>, std::vector<double>> ea({population}, variation, objectives,
                                                         evosig::random::Rng(seed));
  // The initial population, then `generations` batches of children.
  for (std::size_t g = 0; g <= generations; ++g) {
    const auto& batch = ea.Ask();
    std::vector<std::vector<double>> outcomes;
    outcomes.reserve(batch.size());
    for (const auto& x : batch) outcomes.push_back(problem.evaluate(x));
    ea.Tell(std::move(outcomes));
  }
  std::vector<std::vector<double>> front;
  for (const auto& individual : ea.population())
    if (individual.rank == 0) front.push_back(individual.outcome);
  for (const auto& point : front) {
    for (std::size_t k = 0; k < point.size(); ++k) std::printf(k ? " %.17g" : "%.17g", point[k]);
    std::printf("\n");
  }
  const std::vector<double> reference(problem.objectives, 1.1);
  std::printf("hypervolume %.10f\n", ev::Hypervolume(front, reference));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs evosig's NSGA-II on ZDT1-3 / DTLZ2 and prints the final front and hypervolume"};
  std::string problem_name = "zdt1";
  std::size_t population = 100, generations = 250;
  std::uint64_t seed = 1;
  std::string mutation_form = "bounded";
  evosig::moea::RealVariationSettings settings;
  settings.crossover_probability = 0.9;
  settings.crossover_eta = 20.0;
  settings.crossover_gene_probability = 0.5;
  settings.mutation_eta = 20.0;
  double mutation_probability = -1.0;  // default 1/n
  app.add_option("--problem", problem_name, "zdt1, zdt2, zdt3 or dtlz2")->capture_default_str();
  app.add_option("--pop", population, "population size (multiple of 4)")->capture_default_str();
  app.add_option("--gens", generations, "generations of children after the initial population")->capture_default_str();
  app.add_option("--seed", seed, "random seed")->capture_default_str();
  app.add_option("--cx-prob", settings.crossover_probability, "SBX probability per pair")->capture_default_str();
  app.add_option("--cx-eta", settings.crossover_eta, "SBX distribution index")->capture_default_str();
  app.add_option("--cx-gene-prob", settings.crossover_gene_probability, "SBX probability per variable")
      ->capture_default_str();
  app.add_option("--mut-prob", mutation_probability, "mutation probability per variable (default 1/n)");
  app.add_option("--mut-eta", settings.mutation_eta, "polynomial mutation distribution index")->capture_default_str();
  app.add_option("--mutation", mutation_form, "polynomial form: bounded (Deb/DEAP) or simple (sferes2)")
      ->check(CLI::IsMember({"bounded", "simple"}))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const auto problem = evosig::moea::FindBenchmarkProblem(problem_name);
  if (!problem) {
    std::fprintf(stderr, "unknown problem %s (zdt1, zdt2, zdt3, dtlz2)\n", problem_name.c_str());
    return 2;
  }
  settings.mutation_probability =
      mutation_probability >= 0.0 ? mutation_probability : 1.0 / static_cast<double>(problem->variables);
  settings.mutation_form =
      mutation_form == "simple" ? evosig::moea::PolynomialForm::kSimple : evosig::moea::PolynomialForm::kBoundaryAware;
  try {
    return Run(*problem, population, generations, seed, settings);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
