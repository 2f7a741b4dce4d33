#include "common/genome/encoding.h"

#include <array>
#include <deque>
#include <stdexcept>

namespace evosig::genome {
namespace {

using v1::Activation;
constexpr std::array<Activation, 4> kFourFunctions = {Activation::ACTIVATION_SINE, Activation::ACTIVATION_SIGMOID,
                                                      Activation::ACTIVATION_GAUSSIAN, Activation::ACTIVATION_LINEAR};
constexpr std::array<Activation, 5> kFiveFunctions = {Activation::ACTIVATION_SINE, Activation::ACTIVATION_SIGMOID,
                                                      Activation::ACTIVATION_GAUSSIAN, Activation::ACTIVATION_LINEAR,
                                                      Activation::ACTIVATION_TANH_SINE};

// CPG, CPG-f/b and ANN query (x1, y1, x2, y2, bias); SUPG queries (x, y, timer, bias).
const std::array<EncodingTraits, 5> kBuiltIn = {{
    {v1::ENCODING_DIRECT, "direct", false, 0, 0, {}, "Direct"},
    {v1::ENCODING_CPG, "cpg", true, 5, 2, kFourFunctions, "CPG"},
    {v1::ENCODING_CPG_FB, "cpg-fb", true, 5, 2, kFourFunctions, "CPG-f/b"},
    {v1::ENCODING_ANN, "ann", true, 5, 2, kFourFunctions, "ANN"},
    {v1::ENCODING_SUPG, "supg", true, 4, 2, kFiveFunctions, "SUPG"},
}};
constexpr std::array<v1::Encoding, 5> kAll = {v1::ENCODING_DIRECT, v1::ENCODING_CPG, v1::ENCODING_CPG_FB,
                                              v1::ENCODING_ANN, v1::ENCODING_SUPG};

// The built-in five, then whatever was registered (a deque keeps references stable).
std::deque<EncodingTraits>& Registry() {
  static std::deque<EncodingTraits> registry(kBuiltIn.begin(), kBuiltIn.end());
  return registry;
}

}  // namespace

void RegisterEncodingTraits(const EncodingTraits& traits) {
  for (const auto& t : Registry())
    if (t.encoding == traits.encoding || t.name == traits.name)
      throw std::invalid_argument("encoding " + std::string(traits.name) + " (" +
                                  std::to_string(static_cast<int>(traits.encoding)) + ") is already registered");
  Registry().push_back(traits);
}

const EncodingTraits& TraitsOf(v1::Encoding encoding) {
  for (const auto& t : Registry())
    if (t.encoding == encoding) return t;
  throw std::invalid_argument("unknown encoding " + std::to_string(static_cast<int>(encoding)));
}

std::optional<v1::Encoding> EncodingFromName(std::string_view name) {
  for (const auto& t : Registry())
    if (t.name == name) return t.encoding;
  return std::nullopt;
}

std::string_view EncodingName(v1::Encoding encoding) {
  for (const auto& t : Registry())
    if (t.encoding == encoding) return t.name;
  return "unknown";
}

std::span<const v1::Encoding> AllEncodings() { return kAll; }

std::vector<const EncodingTraits*> RegisteredEncodings() {
  std::vector<const EncodingTraits*> all;
  for (const auto& t : Registry()) all.push_back(&t);
  return all;
}

std::vector<std::string> EncodingNames() {
  std::vector<std::string> names;
  for (const auto& t : Registry()) names.emplace_back(t.name);
  return names;
}

std::string EncodingChoices() {
  const auto names = EncodingNames();
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return text;
}

std::size_t EncodingRank(std::string_view name) {
  const auto& registry = Registry();
  for (std::size_t i = 0; i < registry.size(); ++i)
    if (registry[i].name == name) return i;
  return registry.size();
}

}  // namespace evosig::genome
