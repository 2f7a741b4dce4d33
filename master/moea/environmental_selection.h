// The survival step of NSGA-II: rank a population, keep whole fronts while they fit and fill the
// rest from the next front by descending crowding distance.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "master/moea/objectives.h"

namespace evosig::moea {

struct Ranking {
  std::vector<std::size_t> rank;       // per member: index of its front (0 = non-dominated)
  std::vector<double> crowding;        // per member: crowding distance within its front
  std::vector<std::size_t> survivors;  // indices of the kept members, in the order they are kept
};

// Ranks every member and keeps `keep` of them (all when keep >= size). Survivors come front by
// front; within a whole front in ascending index; the truncated front by descending crowding
// distance, ties by ascending index. Deterministic: no random numbers are used.
Ranking RankAndSelect(std::span<const Objectives> population, std::size_t keep);

}  // namespace evosig::moea
