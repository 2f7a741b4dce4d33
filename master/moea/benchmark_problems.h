// Standard multi-objective test problems (minimised, variables in [0, 1]) used to validate NSGA-II:
// ZDT1-3 (Zitzler, Deb & Thiele 2000) and DTLZ2 (Deb, Thiele, Laumanns & Zitzler 2002).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "master/moea/objective_function.h"

namespace evosig::moea {

struct BenchmarkProblem {
  std::string_view name;
  std::size_t variables;
  std::size_t objectives;
  std::vector<double> (*evaluate)(std::span<const double> x);
};

std::vector<double> Zdt1(std::span<const double> x);
std::vector<double> Zdt2(std::span<const double> x);
std::vector<double> Zdt3(std::span<const double> x);
// DTLZ2 with 3 objectives (x.size() - 2 distance variables).
std::vector<double> Dtlz2(std::span<const double> x);

// zdt1, zdt2, zdt3 (30 variables), dtlz2 (12 variables, 3 objectives).
std::optional<BenchmarkProblem> FindBenchmarkProblem(std::string_view name);

// For outcomes that already are the problem's minimised objectives: negates them for NSGA-II.
class MinimisedObjectives final : public ObjectiveFunction<std::vector<double>> {
 public:
  explicit MinimisedObjectives(std::size_t count) : count_(count) {}
  std::size_t ObjectiveCount() const override { return count_; }
  std::vector<Objectives> Compute(std::span<const std::vector<double>* const> population) const override;

 private:
  std::size_t count_;
};

}  // namespace evosig::moea
