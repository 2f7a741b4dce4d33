// Gait frequency of a joint target signal (protocol §7; the paper reports e.g. 3.81 ± 0.73 Hz for
// SUPG), in the two ways evosig computes it: as the authors' servo_frequency() counts it, and as
// the dominant DFT frequency.
#pragma once

#include <span>

namespace evosig::analysis {

// The authors' count (Simu::servo_frequency, docs/fidelity.md): the direction of each sample step
// is +1 (rises), -1 (falls) or 0 (equal); a descending onset is a -1 that follows a 0 or a +1,
// i.e. a local maximum or the end of a plateau. Returns the number of onsets.
int DescendingOnsets(std::span<const double> signal);

// The frequency (Hz) of the largest DFT magnitude |X_k| for 1 ≤ k ≤ n/2, after removing the mean
// (so DC never wins). With `interpolate`, the peak bin is refined by fitting a parabola through the
// magnitudes of bins k-1, k, k+1 (not at the ends of the range), which recovers frequencies between
// bins. Returns 0 for fewer than 4 samples or a constant signal. sample_period > 0 in seconds.
double DominantFrequency(std::span<const double> signal, double sample_period, bool interpolate = true);

}  // namespace evosig::analysis
