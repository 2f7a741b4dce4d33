#include "master/analysis/gait_frequency.h"

#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace evosig::analysis {

int DescendingOnsets(std::span<const double> signal) {
  int onsets = 0;
  int previous_direction = 0;
  for (std::size_t i = 1; i < signal.size(); ++i) {
    const int direction = signal[i] < signal[i - 1] ? -1 : (signal[i] > signal[i - 1] ? 1 : 0);
    // The first direction has no predecessor to follow, as in the original loop.
    if (i >= 2 && direction == -1 && previous_direction != -1) ++onsets;
    previous_direction = direction;
  }
  return onsets;
}

double DominantFrequency(std::span<const double> signal, double sample_period, bool interpolate) {
  if (!(sample_period > 0.0)) throw std::invalid_argument("DominantFrequency: sample period <= 0");
  const std::size_t n = signal.size();
  if (n < 4) return 0.0;
  const double mean = std::accumulate(signal.begin(), signal.end(), 0.0) / static_cast<double>(n);
  // A direct DFT: the signals are a few hundred samples (334 control steps), O(n²) is nothing.
  const std::size_t half = n / 2;
  std::vector<double> magnitude(half + 1, 0.0);
  for (std::size_t k = 1; k <= half; ++k) {
    double re = 0.0, im = 0.0;
    for (std::size_t t = 0; t < n; ++t) {
      // (k t) mod n keeps the angle small, so long signals lose no precision in sin/cos.
      const double angle = 2.0 * std::numbers::pi * static_cast<double>((k * t) % n) / static_cast<double>(n);
      const double x = signal[t] - mean;
      re += x * std::cos(angle);
      im -= x * std::sin(angle);
    }
    magnitude[k] = std::hypot(re, im);
  }
  std::size_t peak = 1;
  for (std::size_t k = 2; k <= half; ++k)
    if (magnitude[k] > magnitude[peak]) peak = k;
  // Constant signal: all magnitudes are rounding noise of zero.
  const double scale =
      std::accumulate(signal.begin(), signal.end(), 0.0, [&](double s, double x) { return s + std::fabs(x - mean); });
  if (magnitude[peak] <= 1e-12 * (scale + 1e-300)) return 0.0;
  double bin = static_cast<double>(peak);
  if (interpolate && peak > 1 && peak < half) {
    const double alpha = magnitude[peak - 1], beta = magnitude[peak], gamma = magnitude[peak + 1];
    const double denominator = alpha - 2.0 * beta + gamma;
    if (denominator < 0.0) bin += 0.5 * (alpha - gamma) / denominator;
  }
  return bin / (static_cast<double>(n) * sample_period);
}

}  // namespace evosig::analysis
