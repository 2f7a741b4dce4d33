// `evosig-master merge OUT DIR...`: one analysis of an experiment split over several masters by
// encoding (docs/deployment.md, "Past one master"). Each DIR is a finished run of the same experiment
// restricted to some of its encodings (config `encodings`); the parts' own rows, champions and
// recovery individuals are joined into OUT, and the final tables are merged from them in the same
// fixed order a single master uses, so OUT/results is byte-identical to a run of the whole experiment
// by one master (every job's seed comes from the experiment seed and its own key, never from which
// other jobs share its master).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace evosig::commands {

struct MergeOptions {
  std::filesystem::path out;
  std::vector<std::filesystem::path> parts;
  // The whole experiment's config (optional): fixes the encodings' order and checks that every part
  // is it restricted to its encodings. Without it, the order is the parts' in the order given.
  std::string config_file;
  bool report = true;
  std::string python;
};

// 0 merged (and reported), 1 failure, 2 parts that do not belong together (the error says why).
int MergeCommand(const MergeOptions& options);

}  // namespace evosig::commands
