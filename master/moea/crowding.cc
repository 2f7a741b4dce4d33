#include "master/moea/crowding.h"

#include <algorithm>
#include <numeric>

namespace evosig::moea {

std::vector<double> CrowdingDistances(std::span<const Objectives> population, std::span<const std::size_t> front) {
  const std::size_t size = front.size();
  std::vector<double> distance(size, 0.0);
  if (size <= 2) {
    std::fill(distance.begin(), distance.end(), kVeryLargeCrowding);
    return distance;
  }
  std::vector<bool> boundary(size, false);
  const std::size_t objective_count = population[front[0]].size();
  std::vector<std::size_t> order(size);  // positions in `front`
  for (std::size_t m = 0; m < objective_count; ++m) {
    auto value = [&](std::size_t position) { return population[front[position]][m]; };
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return value(a) < value(b); });
    boundary[order.front()] = true;
    boundary[order.back()] = true;
    const double range = value(order.back()) - value(order.front());
    if (range == 0.0) continue;
    for (std::size_t k = 1; k + 1 < size; ++k)
      distance[order[k]] += (value(order[k + 1]) - value(order[k - 1])) / range;
  }
  for (std::size_t k = 0; k < size; ++k)
    if (boundary[k]) distance[k] = kVeryLargeCrowding;
  return distance;
}

}  // namespace evosig::moea
