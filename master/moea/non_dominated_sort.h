// Deb's fast non-dominated sort (O(M N^2)), as sferes2's dom_sort.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "master/moea/objectives.h"

namespace evosig::moea {

// The fronts, best first; each front lists indices into `population` in ascending order, so the
// result depends on nothing but the objective values and their order.
std::vector<std::vector<std::size_t>> NonDominatedFronts(std::span<const Objectives> population);

}  // namespace evosig::moea
