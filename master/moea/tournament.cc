#include "master/moea/tournament.h"

#include <stdexcept>

#include "master/moea/dominance.h"

namespace evosig::moea {

std::size_t TournamentWinner(std::size_t a, std::size_t b, std::span<const Objectives> objectives,
                             std::span<const double> crowding, random::Rng& rng) {
  const int flag = DominanceFlag(objectives[a], objectives[b]);
  if (flag == 1) return a;
  if (flag == -1) return b;
  if (crowding[a] > crowding[b]) return a;
  if (crowding[b] > crowding[a]) return b;
  return rng.Below(2) == 0 ? a : b;
}

std::vector<std::pair<std::size_t, std::size_t>> SelectMatingPairs(std::span<const Objectives> objectives,
                                                                   std::span<const double> crowding, random::Rng& rng) {
  const std::size_t n = objectives.size();
  if (n == 0 || n % 4 != 0 || crowding.size() != n)
    throw std::invalid_argument(
        "mating selection needs a population whose size is a positive "
        "multiple of 4, with one crowding distance per member");
  const std::vector<std::size_t> a1 = rng.Permutation(n);
  const std::vector<std::size_t> a2 = rng.Permutation(n);
  auto t = [&](std::size_t x, std::size_t y) { return TournamentWinner(x, y, objectives, crowding, rng); };
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  pairs.reserve(n / 2);
  for (std::size_t i = 0; i < n; i += 4) {
    const std::size_t p1 = t(a1[i], a1[i + 1]);
    const std::size_t p2 = t(a1[i + 2], a1[i + 3]);
    pairs.emplace_back(p1, p2);
    const std::size_t p3 = t(a2[i], a2[i + 1]);
    const std::size_t p4 = t(a2[i + 2], a2[i + 3]);
    pairs.emplace_back(p3, p4);
  }
  return pairs;
}

}  // namespace evosig::moea
