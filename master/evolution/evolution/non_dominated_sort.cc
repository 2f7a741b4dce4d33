#include "evolution/non_dominated_sort.h"

#include <algorithm>

#include "evolution/dominance.h"

namespace evosig::evolution {

std::vector<std::vector<std::size_t>> NonDominatedFronts(std::span<const Objectives> population) {
  const std::size_t n = population.size();
  std::vector<std::vector<std::size_t>> dominated_by(n);  // dominated_by[p]: those p dominates
  std::vector<std::size_t> domination_count(n, 0);        // how many dominate p
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q = p + 1; q < n; ++q) {
      const int flag = DominanceFlag(population[p], population[q]);
      if (flag == 1) {
        dominated_by[p].push_back(q);
        ++domination_count[q];
      } else if (flag == -1) {
        dominated_by[q].push_back(p);
        ++domination_count[p];
      }
    }

  std::vector<std::vector<std::size_t>> fronts;
  std::vector<std::size_t> current;
  for (std::size_t p = 0; p < n; ++p)
    if (domination_count[p] == 0) current.push_back(p);
  while (!current.empty()) {
    std::vector<std::size_t> next;
    for (std::size_t p : current)
      for (std::size_t q : dominated_by[p])
        if (--domination_count[q] == 0) next.push_back(q);
    std::sort(next.begin(), next.end());
    fronts.push_back(std::move(current));
    current = std::move(next);
  }
  return fronts;
}

}  // namespace evosig::evolution
