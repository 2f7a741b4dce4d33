// The champion of a final population (protocol §6.2): the living individual with the best obj0 among
// those whose trajectory angle satisfies |delta| <= max_angle_degrees (1 degree).
// The protocol is silent when nobody qualifies; then, in this order:
//   1. no living individual has |delta| <= max_angle_degrees: the living individual with the
//      smallest |delta|, ties broken by the best obj0;
//   2. every individual is dead: index 0.
// Remaining ties go to the lowest index. |delta| is the raw angle, not the rounded obj1.
#pragma once

#include <cstddef>
#include <span>

#include "master/hexapod/hexapod_objectives.h"
#include "proto/evaluation.pb.h"

namespace evosig::hexapod {

struct ChampionSettings {
  double max_angle_degrees = 1.0;
  HexapodObjectiveSettings objectives;  // goal and rounding of obj0
};

enum class ChampionKind { kQualified, kSmallestAngleFallback, kAllDeadFallback };

struct Champion {
  std::size_t index = 0;
  ChampionKind kind = ChampionKind::kAllDeadFallback;
};

// `population` must not be empty (std::invalid_argument).
Champion SelectChampion(std::span<const v1::EvaluationResult* const> population, const ChampionSettings& settings = {});

}  // namespace evosig::hexapod
