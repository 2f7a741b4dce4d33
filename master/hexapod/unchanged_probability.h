// The chance that one call of the mutation operator (genome_variation.h) leaves a genome exactly as it
// was: the expected share of a signature's mutants that are clones of their champion (docs/analysis.md,
// "Unchanged mutants"). Closed form, read off the operators as they are written:
//   Direct: every gene is left alone unless it is drawn for mutation (p_m k); a gene sitting at a bound
//     of [0, 1] is drawn half the time towards that bound and clipped back, so it changes with p_m k / 2.
//   CPPN (cppn_mutation.h, steps 1-6): each connection as a Direct gene (p_weight k, halved at a bound of
//     its gene (w + 2) / 4); each hidden and output neuron keeps its activation unless redrawn (p_af k)
//     to another one (a redraw picks its own function with the share of that function in the list);
//     add connection changes the genome when drawn (p_add_connection k) unless no target can be drawn or
//     the connection limit is reached, but a delete connection that then removes the very edge just
//     added (one chance in E + 1) restores it; delete connection changes it when there is a
//     connection; add neuron when there is a connection and room; delete neuron when there is a
//     hidden neuron.
// With the protocol's rates, no weight at a bound and n_af functions this is the issue-21 form
//   0.9^E (1 - 0.01 (1 - 1/n_af))^N 0.95 0.9 0.95 (0.99 with hidden neurons),
// up to the add-then-delete term (+0.05 * 0.1 / (E + 1) of the structural factor).
#pragma once

#include "master/hexapod/genome_variation.h"
#include "proto/genome.pb.h"

namespace evosig::hexapod {

// P(MutateGenome(genome, settings, intensity, rng) leaves `genome` byte-for-byte unchanged), over rng.
// `genome` must be valid (ValidateGenome).
double UnchangedProbability(const v1::Genome& genome, const GenomeVariationSettings& settings, double intensity);

}  // namespace evosig::hexapod
