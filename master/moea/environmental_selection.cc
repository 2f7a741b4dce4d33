#include "master/moea/environmental_selection.h"

#include <algorithm>

#include "master/moea/crowding.h"
#include "master/moea/non_dominated_sort.h"

namespace evosig::moea {

Ranking RankAndSelect(std::span<const Objectives> population, std::size_t keep) {
  Ranking ranking;
  const std::size_t n = population.size();
  ranking.rank.assign(n, 0);
  ranking.crowding.assign(n, 0.0);
  keep = std::min(keep, n);

  const auto fronts = NonDominatedFronts(population);
  for (std::size_t f = 0; f < fronts.size(); ++f) {
    const std::vector<double> distances = CrowdingDistances(population, fronts[f]);
    for (std::size_t k = 0; k < fronts[f].size(); ++k) {
      ranking.rank[fronts[f][k]] = f;
      ranking.crowding[fronts[f][k]] = distances[k];
    }
  }

  ranking.survivors.reserve(keep);
  for (const auto& front : fronts) {
    const std::size_t room = keep - ranking.survivors.size();
    if (room == 0) break;
    if (front.size() <= room) {
      ranking.survivors.insert(ranking.survivors.end(), front.begin(), front.end());
      continue;
    }
    std::vector<std::size_t> by_crowding(front.begin(), front.end());
    std::stable_sort(by_crowding.begin(), by_crowding.end(),
                     [&](std::size_t a, std::size_t b) { return ranking.crowding[a] > ranking.crowding[b]; });
    ranking.survivors.insert(ranking.survivors.end(), by_crowding.begin(),
                             by_crowding.begin() + static_cast<std::ptrdiff_t>(room));
  }
  return ranking;
}

}  // namespace evosig::moea
