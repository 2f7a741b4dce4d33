// Pareto dominance with "greater is better" on every objective (sferes2's fit::dominate_flag).
#pragma once

#include "master/moea/objectives.h"

namespace evosig::moea {

// True when a is at least as good as b on every objective and strictly better on one.
bool Dominates(const Objectives& a, const Objectives& b);

// +1 if a dominates b, -1 if b dominates a, 0 if neither (incl. equal vectors).
int DominanceFlag(const Objectives& a, const Objectives& b);

}  // namespace evosig::moea
