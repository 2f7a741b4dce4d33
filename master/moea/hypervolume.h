// Exact hypervolume of a set of points under minimisation: the measure of the region dominated by
// the set and bounded by the reference point. Points that do not strictly dominate the reference
// on every objective contribute nothing and are ignored.
// Two objectives: a sweep (O(n log n)). More: slicing along the last objective (HSO), each slice
// an exact hypervolume one dimension lower (O(n^(d-1) log n), ample for fronts of a few hundred).
#pragma once

#include <span>
#include <vector>

namespace evosig::moea {

double Hypervolume(std::span<const std::vector<double>> points, std::span<const double> reference);

}  // namespace evosig::moea
