// The protocol's settling test (§1.4 steps 1 and 4): the torso is stable once it has moved less than a
// tolerance on more than a given number of consecutive steps.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

namespace evosig::sim {

class StillnessCounter {
 public:
  StillnessCounter(const std::array<double, 3>& start, double tolerance, std::uint32_t needed)
      : previous_(start), tolerance_(tolerance), needed_(needed) {}

  // Records the torso position after one more step; true once it counts as stable.
  bool Observe(const std::array<double, 3>& position) {
    const double dx = position[0] - previous_[0], dy = position[1] - previous_[1], dz = position[2] - previous_[2];
    still_ = std::sqrt(dx * dx + dy * dy + dz * dz) < tolerance_ ? still_ + 1 : 0;
    previous_ = position;
    return stable();
  }
  bool stable() const { return still_ > needed_; }

 private:
  std::array<double, 3> previous_;
  double tolerance_;
  std::uint32_t needed_;
  std::uint32_t still_ = 0;
};

}  // namespace evosig::sim
