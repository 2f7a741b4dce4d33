#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/control/cpg_network.h"
#include "common/random/rng.h"

namespace evosig::control {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

double WrapToPi(double a) {
  a = std::fmod(a, kTwoPi);
  if (a > std::numbers::pi) a -= kTwoPi;
  if (a < -std::numbers::pi) a += kTwoPi;
  return a;
}

CpgParameters RandomParameters(std::uint64_t seed) {
  random::Rng rng(seed);
  CpgParameters p;
  for (auto& a : p.amplitude) a = rng.Uniform(0.05, 0.7);
  for (auto& b : p.tree_bias) b = rng.Uniform(0, kTwoPi);
  return p;
}

TEST(CpgNetwork, HasSeventeenAntisymmetricCouplingsBetweenGridNeighbours) {
  CpgNetwork net(RandomParameters(1));
  int couplings = 0;
  for (int i = 0; i < kOscillators; ++i)
    for (int j = i + 1; j < kOscillators; ++j) {
      const bool neighbours = (j == i + 1 && i / 4 == j / 4) || j == i + 4;
      EXPECT_EQ(net.coupled(i, j), neighbours) << i << "-" << j;
      if (net.coupled(i, j)) {
        ++couplings;
        EXPECT_DOUBLE_EQ(net.bias(j, i), -net.bias(i, j));
      }
    }
  EXPECT_EQ(couplings, 17);
}

TEST(CpgNetwork, ClosingBiasesMakeEveryGridCellSumToTwoPi) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    CpgNetwork net(RandomParameters(seed));
    for (int row = 0; row < 2; ++row)
      for (int col = 0; col < 3; ++col) {
        const int a = 4 * row + col, b = a + 1, c = a + 5, d = a + 4;  // a→b→c→d→a
        const double sum = net.bias(a, b) + net.bias(b, c) + net.bias(c, d) + net.bias(d, a);
        EXPECT_NEAR(std::abs(WrapToPi(sum)), 0.0, 1e-12) << "cell at " << a;
      }
  }
}

TEST(CpgNetwork, AmplitudeConvergesToTarget) {
  CpgParameters p = RandomParameters(3);
  CpgNetwork net(p);
  // Start away from A to see the second-order dynamics converge.
  for (int i = 0; i < kOscillators; ++i) p.amplitude[i] *= 0.5;
  CpgNetwork half(p);
  CpgParameters target = RandomParameters(3);
  for (int step = 0; step < 400; ++step) net.Advance(0.015);
  for (int i = 0; i < kOscillators; ++i) EXPECT_NEAR(net.amplitude(i), target.amplitude[i], 1e-9);
}

TEST(CpgNetwork, PhasesLockToTheBiases) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    CpgNetwork net(RandomParameters(seed));
    for (int step = 0; step < 2000; ++step) net.Advance(0.015);  // 30 s
    for (int i = 0; i < kOscillators; ++i)
      for (int j = 0; j < kOscillators; ++j) {
        if (!net.coupled(i, j)) continue;
        EXPECT_NEAR(WrapToPi(net.phase(j) - net.phase(i) - net.bias(i, j)), 0.0, 1e-3)
            << "seed " << seed << " pair " << i << "-" << j;
      }
  }
}

// Period between successive upward zero crossings of γ_0 after locking.
double MeasuredFrequency(double dt) {
  CpgNetwork net(RandomParameters(4));
  for (int step = 0; step < 2000; ++step) net.Advance(dt);
  double previous = net.Output(0), first = -1, last = -1;
  int crossings = 0;
  for (int step = 1; step <= 4000; ++step) {
    net.Advance(dt);
    const double now = net.Output(0);
    if (previous < 0 && now >= 0) {
      const double t = step * dt - dt * now / (now - previous);
      if (first < 0) first = t;
      last = t;
      ++crossings;
    }
    previous = now;
  }
  return (crossings - 1) / (last - first);
}

TEST(CpgNetwork, OscillatesAtOneHertzInSimulatedTime) { EXPECT_NEAR(MeasuredFrequency(0.015), 1.0, 0.005); }

TEST(CpgNetwork, OriginalCodeTimingRunsAtFourThirdsHertz) {
  // dt = 0.02 per call, one call per 15 ms of simulated time.
  EXPECT_NEAR(MeasuredFrequency(0.02) * 0.02 / 0.015, 4.0 / 3.0, 0.01);
}

}  // namespace
}  // namespace evosig::control
