// What `evosig-master replay DIR WHAT` re-evaluates, parsed from WHAT:
//   supg/3               the champion of SUPG replicate 3 (also supg/r03)
//   supg/3/k=1/17        mutant 17 of that champion's signature at intensity k = 1
//   supg/3/scenario=2/best  the best individual of the last generation of recovery scenario 2 (1-based)
//   path/to/genome.json  a genome file (protobuf JSON), on the run's settings
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "proto/genome.pb.h"

namespace evosig::replay {

class InvalidReplayTarget : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReplayTarget {
  enum class Kind { kChampion, kMutant, kRecoveryBest, kGenomeFile };
  Kind kind = Kind::kChampion;
  v1::Encoding encoding = v1::ENCODING_UNSPECIFIED;
  std::uint32_t replicate = 0;
  std::string intensity;       // kMutant: as written (compared with the configured intensities by value)
  std::uint32_t mutant = 0;    // kMutant: index at that intensity
  std::uint32_t scenario = 0;  // kRecoveryBest: 1-based, as in recovery.csv
  std::string genome_file;     // kGenomeFile
};

// Throws InvalidReplayTarget naming what is wrong. A WHAT that names an existing file is a genome file.
ReplayTarget ParseReplayTarget(const std::string& what);

// "supg_r03", "supg_r03_k1_m17", "supg_r03_s2_best", or the genome file's stem: for output file names.
std::string ReplayName(const ReplayTarget& target);

}  // namespace evosig::replay
