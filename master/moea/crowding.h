// Crowding distance within one front (Deb 2001 p. 248, as sferes2's crowd::assign_crowd).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "master/moea/objectives.h"

namespace evosig::moea {

// sferes2's "infinite" distance. It is a finite number so distances stay comparable and printable.
inline constexpr double kVeryLargeCrowding = 1e14;

// Distances of the members of `front` (indices into `population`), in the order of `front`.
// - A front of one or two members: every member gets kVeryLargeCrowding.
// - Otherwise, per objective, the members are sorted by value (stable, ties by position in
//   `front`); the first and last get kVeryLargeCrowding, each inner member adds
//   (f_next - f_prev) / (f_max - f_min), or 0 when the range is 0.
// - A member that is a boundary on any objective keeps exactly kVeryLargeCrowding. sferes2
//   overwrote boundaries with 1e14 in single precision, where 1e14 + (a contribution <= M) is
//   still 1e14, so this is what it computed; it also makes the value independent of the order of
//   the objectives.
std::vector<double> CrowdingDistances(std::span<const Objectives> population, std::span<const std::size_t> front);

}  // namespace evosig::moea
