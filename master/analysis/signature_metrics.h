// The two coordinates of a mutant in the evolvability signature (protocol §7): f1, the relative change
// of forward displacement, and f2, the gait diversity (one minus the normalised mutual information
// of the parent's and the mutant's binary behaviour vectors).
#pragma once

#include <cstddef>
#include <string_view>

namespace evosig::analysis {

// f1 reported when the parent did not move (P = 0) but the mutant did: the relative change is
// undefined, so it saturates at ±this (finite, so CSVs stay numeric; far outside any plot range).
inline constexpr double kSaturatedPerformanceChange = 1e6;

// f1 = (P' - P) / |P|. Identical to the protocol's (P' - P) / P for every P > 0 (a champion walks forward);
// dividing by |P| keeps "f1 > 0 = the mutant walked further forward" if a parent ever went backward.
// P = 0: 0 when P' = 0, else ±kSaturatedPerformanceChange by the sign of P'. A non-finite P or P'
// (a simulation that blew up) gives -kSaturatedPerformanceChange: such a mutant counts as lethal.
// The result is always finite.
double PerformanceChange(double parent_displacement, double mutant_displacement);

// Corrected Shannon entropy (nats) of the bits 0..entries-1 of one packed vector, with Roulston's
// bias correction (S - 1)/(2N): S = number of bit values that occur (1 or 2), N = entries.
double CorrectedEntropy(std::string_view packed, std::size_t entries);

// Corrected joint entropy of the bit pairs (a_k, b_k): raw + (S_a + S_b - S_joint - 1)/(2N).
double CorrectedJointEntropy(std::string_view packed_a, std::string_view packed_b, std::size_t entries);

// f2 = 1 - (H(A) + H(B) - H(A,B)) / max(H(A), H(B)) over the first `entries` bits of two packed
// behaviour vectors (bit k = LSB-first bit k&7 of byte k>>3, as common/util/contact_bits.h), with
// the corrected entropies above. max(H) = 0 (both vectors constant): 0 if equal, else 1.
// The raw value is returned, not clipped: with the corrections it may leave [0, 1] slightly (e.g.
// a constant parent and a varying mutant give 1 - 1/(2N H_corr(B)), just below 1).
// Identical vectors give exactly 0; complementary vectors also give 0 (each determines the other).
// Throws std::invalid_argument if either vector holds fewer than `entries` bits.
double GaitDiversity(std::string_view packed_a, std::string_view packed_b, std::size_t entries);

}  // namespace evosig::analysis
