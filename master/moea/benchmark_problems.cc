#include "master/moea/benchmark_problems.h"

#include <cmath>
#include <numbers>

namespace evosig::moea {
namespace {

// 1 + 9 * mean of x[1..n-1], the ZDT distance function.
double ZdtG(std::span<const double> x) {
  double sum = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) sum += x[i];
  return 1.0 + 9.0 * sum / static_cast<double>(x.size() - 1);
}

}  // namespace

std::vector<double> Zdt1(std::span<const double> x) {
  const double g = ZdtG(x);
  return {x[0], g * (1.0 - std::sqrt(x[0] / g))};
}

std::vector<double> Zdt2(std::span<const double> x) {
  const double g = ZdtG(x);
  return {x[0], g * (1.0 - (x[0] / g) * (x[0] / g))};
}

std::vector<double> Zdt3(std::span<const double> x) {
  const double g = ZdtG(x);
  const double r = x[0] / g;
  return {x[0], g * (1.0 - std::sqrt(r) - r * std::sin(10.0 * std::numbers::pi * x[0]))};
}

std::vector<double> Dtlz2(std::span<const double> x) {
  constexpr std::size_t kObjectives = 3;
  double g = 0.0;
  for (std::size_t i = kObjectives - 1; i < x.size(); ++i) g += (x[i] - 0.5) * (x[i] - 0.5);
  const double half_pi = std::numbers::pi / 2.0;
  const double a = x[0] * half_pi, b = x[1] * half_pi;
  return {(1.0 + g) * std::cos(a) * std::cos(b), (1.0 + g) * std::cos(a) * std::sin(b), (1.0 + g) * std::sin(a)};
}

std::optional<BenchmarkProblem> FindBenchmarkProblem(std::string_view name) {
  if (name == "zdt1") return BenchmarkProblem{"zdt1", 30, 2, &Zdt1};
  if (name == "zdt2") return BenchmarkProblem{"zdt2", 30, 2, &Zdt2};
  if (name == "zdt3") return BenchmarkProblem{"zdt3", 30, 2, &Zdt3};
  if (name == "dtlz2") return BenchmarkProblem{"dtlz2", 12, 3, &Dtlz2};
  return std::nullopt;
}

std::vector<Objectives> MinimisedObjectives::Compute(std::span<const std::vector<double>* const> population) const {
  std::vector<Objectives> objectives;
  objectives.reserve(population.size());
  for (const auto* values : population) {
    Objectives o(values->size());
    for (std::size_t k = 0; k < o.size(); ++k) o[k] = -(*values)[k];
    objectives.push_back(std::move(o));
  }
  return objectives;
}

}  // namespace evosig::moea
