#include "master/hexapod/champion.h"

#include <cmath>
#include <optional>
#include <stdexcept>

namespace evosig::hexapod {

Champion SelectChampion(std::span<const v1::EvaluationResult* const> population, const ChampionSettings& settings) {
  if (population.empty()) throw std::invalid_argument("no champion in an empty population");
  std::optional<std::size_t> qualified, closest;
  double qualified_obj0 = 0.0, closest_angle = 0.0, closest_obj0 = 0.0;
  for (std::size_t i = 0; i < population.size(); ++i) {
    const v1::EvaluationResult& r = *population[i];
    if (!IsAlive(r)) continue;
    const double angle = std::fabs(r.angle_degrees());
    const double obj0 = DistanceObjective(r, settings.objectives);
    if (angle <= settings.max_angle_degrees && (!qualified || obj0 > qualified_obj0)) {
      qualified = i;
      qualified_obj0 = obj0;
    }
    if (!closest || angle < closest_angle || (angle == closest_angle && obj0 > closest_obj0)) {
      closest = i;
      closest_angle = angle;
      closest_obj0 = obj0;
    }
  }
  if (qualified) return {*qualified, ChampionKind::kQualified};
  if (closest) return {*closest, ChampionKind::kSmallestAngleFallback};
  return {0, ChampionKind::kAllDeadFallback};
}

}  // namespace evosig::hexapod
