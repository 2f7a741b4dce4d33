#include "master/hexapod/hexapod_objectives.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace evosig::hexapod {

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

namespace {

// kSpread[v]: the 8 bits of byte v as 8 byte lanes of a word, lane t = bit t, so adding words
// counts set bits per position for up to 255 gaits at once.
constexpr std::array<std::uint64_t, 256> kSpread = [] {
  std::array<std::uint64_t, 256> spread{};
  for (unsigned v = 0; v < 256; ++v)
    for (unsigned t = 0; t < 8; ++t) spread[v] |= static_cast<std::uint64_t>((v >> t) & 1u) << (8 * t);
  return spread;
}();
constexpr std::size_t kMaxLaneAdds = 255;

}  // namespace

std::vector<double> BehaviouralDiversity(std::span<const v1::EvaluationResult* const> population) {
  // Pairwise Hamming distances cost O(N^2 bits / 64) popcounts, and without -mpopcnt (the build
  // targets baseline x86-64) a popcount is a dozen instructions. Per-bit column counts give the
  // same integers in O(N bits): with L living gaits and c_k of them having bit k set,
  //   sum_j Hamming(B_i, B_j) = sum_k (B_i[k] ? L - c_k : c_k) = C + sum_{k : B_i[k] = 1} (L - 2 c_k),
  // C = sum_k c_k (j = i contributes 0 on both sides).
  const std::size_t n = population.size();
  std::vector<std::size_t> living;
  for (std::size_t i = 0; i < n; ++i)
    if (IsAlive(*population[i])) living.push_back(i);
  std::vector<double> diversity(n, 0.0);
  if (living.empty()) return diversity;

  const std::size_t bytes = population[living[0]]->contacts().size();
  auto gait = [&](std::size_t i) { return reinterpret_cast<const unsigned char*>(population[i]->contacts().data()); };
  for (std::size_t i : living)
    if (population[i]->contacts().size() != bytes)
      throw std::invalid_argument("behaviour vectors of different lengths: " + std::to_string(bytes) + " and " +
                                  std::to_string(population[i]->contacts().size()) + " bytes");

  // c_k, by byte lanes flushed before any lane can overflow.
  std::vector<std::int64_t> set_count(bytes * 8, 0);
  std::vector<std::uint64_t> lanes(bytes, 0);
  auto flush = [&] {
    for (std::size_t b = 0; b < bytes; ++b) {
      for (unsigned t = 0; t < 8; ++t) set_count[8 * b + t] += static_cast<std::int64_t>((lanes[b] >> (8 * t)) & 0xffu);
      lanes[b] = 0;
    }
  };
  std::size_t added = 0;
  for (std::size_t i : living) {
    const unsigned char* g = gait(i);
    for (std::size_t b = 0; b < bytes; ++b) lanes[b] += kSpread[g[b]];
    if (++added == kMaxLaneAdds) {
      flush();
      added = 0;
    }
  }
  flush();

  // Per nibble of the gait, the sum of (L - 2 c_k) over its set bits, so a gait's sum is two
  // table look-ups per byte.
  const auto alive = static_cast<std::int64_t>(living.size());
  std::int64_t total_set = 0;
  for (std::int64_t c : set_count) total_set += c;
  std::vector<std::array<std::int64_t, 16>> nibble_sum(2 * bytes);
  for (std::size_t half = 0; half < 2 * bytes; ++half) {
    auto& table = nibble_sum[half];
    table[0] = 0;
    for (unsigned v = 1; v < 16; ++v) {
      const std::size_t k = 4 * half + static_cast<std::size_t>(std::countr_zero(v));
      table[v] = table[v & (v - 1)] + alive - 2 * set_count[k];
    }
  }
  for (std::size_t i : living) {
    const unsigned char* g = gait(i);
    std::int64_t sum = total_set;
    for (std::size_t b = 0; b < bytes; ++b) sum += nibble_sum[2 * b][g[b] & 15u] + nibble_sum[2 * b + 1][g[b] >> 4];
    diversity[i] = static_cast<double>(sum) / static_cast<double>(n);
  }
  return diversity;
}

std::vector<moea::Objectives> HexapodObjectives(std::span<const v1::EvaluationResult* const> population,
                                                const HexapodObjectiveSettings& settings) {
  const std::vector<double> diversity = BehaviouralDiversity(population);
  std::vector<moea::Objectives> objectives(population.size());
  for (std::size_t i = 0; i < population.size(); ++i) {
    const v1::EvaluationResult& r = *population[i];
    if (IsAlive(r))
      objectives[i] = {DistanceObjective(r, settings), AngleObjective(r, settings), diversity[i]};
    else
      objectives[i].assign(kHexapodObjectiveCount, settings.dead_value);
  }
  return objectives;
}

}  // namespace evosig::hexapod
