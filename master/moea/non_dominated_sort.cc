#include "master/moea/non_dominated_sort.h"

#include <algorithm>
#include <stdexcept>

namespace evosig::moea {

std::vector<std::vector<std::size_t>> NonDominatedFronts(std::span<const Objectives> population) {
  const std::size_t n = population.size();
  if (n == 0) return {};
  const std::size_t m = population[0].size();
  // Contiguous copies and a dominance matrix keep the O(M N^2) comparisons free of allocation
  // and pointer chasing (this runs every generation on the merged population).
  std::vector<double> values(n * m);
  for (std::size_t p = 0; p < n; ++p) {
    if (population[p].size() != m) throw std::invalid_argument("objective vectors of different sizes");
    std::copy(population[p].begin(), population[p].end(), values.begin() + static_cast<std::ptrdiff_t>(p * m));
  }
  std::vector<unsigned char> dominates(n * n, 0);   // dominates[p * n + q]: p dominates q
  std::vector<std::size_t> domination_count(n, 0);  // how many dominate p
  for (std::size_t p = 0; p < n; ++p) {
    const double* a = &values[p * m];
    for (std::size_t q = p + 1; q < n; ++q) {
      const double* b = &values[q * m];
      bool a_better = false, b_better = false;
      for (std::size_t k = 0; k < m; ++k) {
        a_better |= a[k] > b[k];
        b_better |= b[k] > a[k];
      }
      if (a_better && !b_better) {
        dominates[p * n + q] = 1;
        ++domination_count[q];
      } else if (b_better && !a_better) {
        dominates[q * n + p] = 1;
        ++domination_count[p];
      }
    }
  }

  std::vector<std::vector<std::size_t>> fronts;
  std::vector<std::size_t> current;
  for (std::size_t p = 0; p < n; ++p)
    if (domination_count[p] == 0) current.push_back(p);
  while (!current.empty()) {
    std::vector<std::size_t> next;
    for (std::size_t p : current) {
      const unsigned char* row = &dominates[p * n];
      for (std::size_t q = 0; q < n; ++q)
        if (row[q] && --domination_count[q] == 0) next.push_back(q);
    }
    std::sort(next.begin(), next.end());
    fronts.push_back(std::move(current));
    current = std::move(next);
  }
  return fronts;
}

}  // namespace evosig::moea
