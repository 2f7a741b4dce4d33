// Dominant frequency of a uniformly sampled signal (SPEC §7 "gait frequency": the joint target
// signals of a controller; the paper reports e.g. 3.81 ± 0.73 Hz for SUPG).
#pragma once

#include <span>

namespace evosig::analysis {

// The frequency (Hz) of the largest DFT magnitude |X_k| for 1 ≤ k ≤ n/2, after removing the mean
// (so DC never wins). With `interpolate`, the peak bin is refined by fitting a parabola through the
// magnitudes of bins k-1, k, k+1 (not at the ends of the range), which recovers frequencies between
// bins. Returns 0 for fewer than 4 samples or a constant signal. sample_period > 0 in seconds.
double DominantFrequency(std::span<const double> signal, double sample_period,
                         bool interpolate = true);

}  // namespace evosig::analysis
