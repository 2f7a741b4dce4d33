// The objective vector of one individual. Everything in master/moea maximises; a problem that
// minimises (ZDT, DTLZ) negates its values in its objective function.
#pragma once

#include <vector>

namespace evosig::evolution {

using Objectives = std::vector<double>;

}  // namespace evosig::evolution
