// The objective vector of one individual. Everything in master/moea maximises; a problem that
// minimises (ZDT, DTLZ) negates its values in its objective function.
#pragma once

#include <vector>

namespace evosig::moea {

using Objectives = std::vector<double>;

}  // namespace evosig::moea
