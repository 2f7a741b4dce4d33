// What each of the five encodings needs from a genome (protocol §3.3): its name, the CPPN's ports and
// the activation functions its neurons may use.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "proto/genome.pb.h"

namespace evosig::genome {

inline constexpr int kDirectGeneCount = 23;  // 12 amplitudes + 11 phase biases
inline constexpr int kDirectAmplitudeGenes = 12;
inline constexpr double kCppnWeightMin = -2.0;
inline constexpr double kCppnWeightMax = 2.0;

struct EncodingTraits {
  v1::Encoding encoding;
  std::string_view name;  // as on the command line and in result tables: direct, cpg, cpg-fb, ann, supg
  bool uses_cppn;
  int cppn_inputs;  // including the bias, which is the last input
  int cppn_outputs;
  std::span<const v1::Activation> activations;  // allowed for hidden and output neurons
  std::string_view label;                       // in the report's tables and figures: Direct, ..., SUPG
};

const EncodingTraits& TraitsOf(v1::Encoding encoding);  // throws std::invalid_argument if unknown
std::optional<v1::Encoding> EncodingFromName(std::string_view name);
std::string_view EncodingName(v1::Encoding encoding);  // "unknown" if not registered
std::span<const v1::Encoding> AllEncodings();          // the paper's five, in its order

// Every encoding known, the paper's five first, then those registered, in registration order: the
// one list the command lines, error messages, result tables and the report (results/schema.json)
// take their names, order and labels from.
std::vector<const EncodingTraits*> RegisteredEncodings();
std::vector<std::string> EncodingNames();
// "direct, cpg, cpg-fb, ann or supg" (and any registered), for help texts and error messages.
std::string EncodingChoices();
// Where a name stands in that list; names not in it come after every registered one.
std::size_t EncodingRank(std::string_view name);

// Adds an encoding to the five built in (its `activations` must outlive the program). Use
// RegisterEncoding (common/control/controller.h), which also registers how it develops. Call it
// before any evaluation starts; throws std::invalid_argument if the number or name is taken.
void RegisterEncodingTraits(const EncodingTraits& traits);

}  // namespace evosig::genome
