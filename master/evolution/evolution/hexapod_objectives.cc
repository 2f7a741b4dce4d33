#include "evolution/hexapod_objectives.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "util/contact_bits.h"

namespace evosig::evolution {

bool IsAlive(const v1::EvaluationResult& result) {
  return !result.dead() && std::isfinite(result.x()) && std::isfinite(result.y()) &&
         std::isfinite(result.angle_degrees());
}

double RoundTo(double v, double resolution) {
  if (!(resolution > 0.0)) return v;
  // Multiply by the inverse and divide back (1/0.01 is exactly 100), so a value on the grid comes
  // out as the double nearest to it, e.g. -1.23 and not -1.2300000000000002.
  const double steps = 1.0 / resolution;
  return std::round(v * steps) / steps;
}

double DistanceObjective(const v1::EvaluationResult& result, const HexapodObjectiveSettings& settings) {
  const double distance = std::hypot(result.x() - settings.goal_x, result.y() - settings.goal_y);
  return RoundTo(-distance, settings.distance_resolution);
}

double AngleObjective(const v1::EvaluationResult& result, const HexapodObjectiveSettings& settings) {
  return RoundTo(-std::fabs(result.angle_degrees()), settings.angle_resolution);
}

std::vector<double> BehaviouralDiversity(std::span<const v1::EvaluationResult* const> population) {
  const std::size_t n = population.size();
  std::vector<std::size_t> living;
  for (std::size_t i = 0; i < n; ++i)
    if (IsAlive(*population[i])) living.push_back(i);
  std::vector<std::uint64_t> sum(n, 0);
  for (std::size_t a = 0; a < living.size(); ++a) {
    const std::string& ba = population[living[a]]->contacts();
    for (std::size_t b = a + 1; b < living.size(); ++b) {
      const std::string& bb = population[living[b]]->contacts();
      if (ba.size() != bb.size())
        throw std::invalid_argument("behaviour vectors of different lengths: " +
                                    std::to_string(ba.size()) + " and " + std::to_string(bb.size()) +
                                    " bytes");
      const std::uint32_t d = HammingDistance(ba, bb);
      sum[living[a]] += d;
      sum[living[b]] += d;
    }
  }
  std::vector<double> diversity(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) diversity[i] = static_cast<double>(sum[i]) / static_cast<double>(n);
  return diversity;
}

std::vector<Objectives> HexapodObjectives(std::span<const v1::EvaluationResult* const> population,
                                          const HexapodObjectiveSettings& settings) {
  const std::vector<double> diversity = BehaviouralDiversity(population);
  std::vector<Objectives> objectives(population.size());
  for (std::size_t i = 0; i < population.size(); ++i) {
    const v1::EvaluationResult& r = *population[i];
    if (IsAlive(r))
      objectives[i] = {DistanceObjective(r, settings), AngleObjective(r, settings), diversity[i]};
    else
      objectives[i].assign(kHexapodObjectiveCount, settings.dead_value);
  }
  return objectives;
}

}  // namespace evosig::evolution
