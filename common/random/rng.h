// A seeded random stream whose whole state is four 64-bit words, so it can be saved in a checkpoint
// and restored to continue the identical sequence. Every distribution is written here: the standard
// library's distributions are implementation-defined and differ between library versions.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace evosig::random {

// SplitMix64 step: used to expand seeds and to derive independent keyed seeds.
std::uint64_t SplitMix64(std::uint64_t& state);

// A seed for the stream identified by (base, a, b, c): the same key always gives the same seed,
// so e.g. a task's seed does not depend on scheduling.
std::uint64_t DeriveSeed(std::uint64_t base, std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0);

// xoshiro256** (Blackman & Vigna), seeded through SplitMix64.
class Rng {
 public:
  using State = std::array<std::uint64_t, 4>;

  explicit Rng(std::uint64_t seed);
  static Rng FromState(const State& state);

  const State& state() const { return state_; }

  std::uint64_t NextU64();
  // Uniform in [0, 1), 53 random bits.
  double Uniform01();
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  // Uniform integer in [0, n), unbiased (rejection); n > 0.
  std::uint64_t Below(std::uint64_t n);
  bool Bernoulli(double p) { return Uniform01() < p; }
  // Standard normal by Box-Muller; no cached second value, so the state stays four words.
  double Normal();

  template <typename T>
  void Shuffle(std::span<T> items) {
    for (std::size_t i = items.size(); i > 1; --i) {
      std::size_t j = static_cast<std::size_t>(Below(i));
      std::swap(items[i - 1], items[j]);
    }
  }
  template <typename T>
  void Shuffle(std::vector<T>& items) {
    Shuffle(std::span<T>(items));
  }

  // 0, 1, ..., n-1 in random order.
  std::vector<std::size_t> Permutation(std::size_t n);

 private:
  Rng() = default;
  State state_{};
};

}  // namespace evosig::random
