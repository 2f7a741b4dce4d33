// The three objectives of protocol §2, computed from the workers' evaluation results:
//   obj0 = -||(x, y) - goal||, rounded to distance_resolution (1 cm);
//   obj1 = -|delta| in degrees, rounded to angle_resolution (0.01 degree);
//   obj2 = (1/N) sum over the living j != i of Hamming(B_i, B_j), N = size of the ranked population;
// a dead individual gets dead_value (-10000) on all three. An individual counts as dead when the
// worker says so or when x, y or delta is not finite.
#pragma once

#include <span>
#include <vector>

#include "master/moea/objective_function.h"
#include "proto/evaluation.pb.h"

namespace evosig::hexapod {

struct HexapodObjectiveSettings {
  double goal_x = 0.0;
  double goal_y = 25.0;
  double distance_resolution = 0.01;  // m; 0 = no rounding
  double angle_resolution = 0.01;     // degrees; 0 = no rounding
  double dead_value = -10000.0;
};

inline constexpr std::size_t kHexapodObjectiveCount = 3;

bool IsAlive(const v1::EvaluationResult& result);

// v rounded to the nearest multiple of resolution (halves away from zero); v if resolution <= 0.
double RoundTo(double v, double resolution);

// obj0 and obj1 of a living individual.
double DistanceObjective(const v1::EvaluationResult& result, const HexapodObjectiveSettings& settings);
double AngleObjective(const v1::EvaluationResult& result, const HexapodObjectiveSettings& settings);

// obj2 of every member: the sum of its Hamming distances to the other living members over the
// population size (0 for the dead, whose final value is dead_value anyway). All living members
// must carry contact vectors of one length (std::invalid_argument otherwise).
std::vector<double> BehaviouralDiversity(std::span<const v1::EvaluationResult* const> population);

std::vector<moea::Objectives> HexapodObjectives(std::span<const v1::EvaluationResult* const> population,
                                                const HexapodObjectiveSettings& settings);

class HexapodObjectiveFunction final : public moea::ObjectiveFunction<v1::EvaluationResult> {
 public:
  explicit HexapodObjectiveFunction(HexapodObjectiveSettings settings = {}) : settings_(settings) {}
  std::size_t ObjectiveCount() const override { return kHexapodObjectiveCount; }
  std::vector<moea::Objectives> Compute(std::span<const v1::EvaluationResult* const> population) const override {
    return HexapodObjectives(population, settings_);
  }
  const HexapodObjectiveSettings& settings() const { return settings_; }

 private:
  HexapodObjectiveSettings settings_;
};

}  // namespace evosig::hexapod
