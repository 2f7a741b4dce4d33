// The identity of a genome: its deterministic protobuf serialization. Two genomes with equal bytes
// develop into the same controller. Exact evaluation reuse (master/scheduling/evaluation_reuse.h) builds its
// task identity on it, and the signature stage uses it to tell a mutant that no mutation changed.
#pragma once

#include <string>

#include "proto/genome.pb.h"

namespace evosig::genome {

std::string GenomeIdentity(const v1::Genome& genome);

inline bool SameGenome(const v1::Genome& a, const v1::Genome& b) { return GenomeIdentity(a) == GenomeIdentity(b); }

}  // namespace evosig::genome
