// Parent selection of NSGA-II as sferes2's _selection / _tournament (protocol §5).
#pragma once

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "common/random/rng.h"
#include "master/moea/objectives.h"

namespace evosig::moea {

// Binary tournament between parents a and b: the one that dominates wins; otherwise the larger
// crowding distance; otherwise a fair coin (drawn only in that case).
std::size_t TournamentWinner(std::size_t a, std::size_t b, std::span<const Objectives> objectives,
                             std::span<const double> crowding, random::Rng& rng);

// The mating pairs of one generation: population size / 2 pairs, each crossed into two children.
// Two permutations a1 and a2 of the parents are drawn (a1 first), then for i = 0, 4, 8, ...:
//   pair 2i/4     = (T(a1[i], a1[i+1]), T(a1[i+2], a1[i+3]))  -> children i, i+1
//   pair 2i/4 + 1 = (T(a2[i], a2[i+1]), T(a2[i+2], a2[i+3]))  -> children i+2, i+3
// with T = TournamentWinner, evaluated in that order. Every parent thus enters exactly two
// tournaments. The population size must be a positive multiple of 4.
std::vector<std::pair<std::size_t, std::size_t>> SelectMatingPairs(std::span<const Objectives> objectives,
                                                                   std::span<const double> crowding, random::Rng& rng);

}  // namespace evosig::moea
