#include "master/replay/replay_target.h"

#include <fmt/format.h>

#include <charconv>
#include <filesystem>
#include <vector>

#include "common/genome/encoding.h"
#include "master/config/context.h"

namespace evosig::replay {
namespace {

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t at; (at = text.find(separator, start)) != std::string::npos; start = at + 1)
    parts.push_back(text.substr(start, at - start));
  parts.push_back(text.substr(start));
  return parts;
}

std::uint32_t Number(const std::string& text, const std::string& what, const std::string& whole) {
  std::uint32_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    throw InvalidReplayTarget(fmt::format("replay '{}': {} '{}' is not a non-negative integer", whole, what, text));
  return value;
}

constexpr const char* kUsage =
    "give ENCODING/REPLICATE (a champion, e.g. supg/3), ENCODING/REPLICATE/k=K/INDEX "
    "(a signature mutant, e.g. supg/3/k=1/17), ENCODING/REPLICATE/scenario=S/best "
    "(a recovery individual, e.g. supg/3/scenario=2/best) or a genome file";

}  // namespace

ReplayTarget ParseReplayTarget(const std::string& what) {
  ReplayTarget target;
  std::error_code error;
  if (std::filesystem::is_regular_file(what, error)) {
    target.kind = ReplayTarget::Kind::kGenomeFile;
    target.genome_file = what;
    return target;
  }
  const auto parts = Split(what, '/');
  if (parts.size() != 2 && parts.size() != 4)
    throw InvalidReplayTarget(fmt::format("replay '{}': not a file, and not a run's individual: {}", what, kUsage));
  const auto encoding = genome::EncodingFromName(parts[0]);
  if (!encoding)
    throw InvalidReplayTarget(
        fmt::format("replay '{}': unknown encoding '{}' ({})", what, parts[0], genome::EncodingChoices()));
  target.encoding = *encoding;
  const std::string replicate = !parts[1].empty() && parts[1][0] == 'r' ? parts[1].substr(1) : parts[1];
  target.replicate = Number(replicate, "replicate", what);
  if (parts.size() == 2) return target;
  if (parts[2].starts_with("k=")) {
    target.kind = ReplayTarget::Kind::kMutant;
    target.intensity = parts[2].substr(2);
    target.mutant = Number(parts[3], "mutant index", what);
    return target;
  }
  if (parts[2].starts_with("scenario=")) {
    if (parts[3] != "best")
      throw InvalidReplayTarget(
          fmt::format("replay '{}': a recovery individual is '.../scenario=S/best', not '{}'", what, parts[3]));
    target.kind = ReplayTarget::Kind::kRecoveryBest;
    target.scenario = Number(parts[2].substr(9), "scenario", what);
    if (target.scenario == 0) throw InvalidReplayTarget(fmt::format("replay '{}': scenarios count from 1", what));
    return target;
  }
  throw InvalidReplayTarget(fmt::format("replay '{}': '{}' is neither k=K nor scenario=S: {}", what, parts[2], kUsage));
}

std::string ReplayName(const ReplayTarget& t) {
  const std::string run = fmt::format("{}_{}", genome::EncodingName(t.encoding), config::ReplicateLabel(t.replicate));
  switch (t.kind) {
    case ReplayTarget::Kind::kChampion:
      return run;
    case ReplayTarget::Kind::kMutant:
      return fmt::format("{}_k{}_m{}", run, t.intensity, t.mutant);
    case ReplayTarget::Kind::kRecoveryBest:
      return fmt::format("{}_s{}_best", run, t.scenario);
    case ReplayTarget::Kind::kGenomeFile:
      break;
  }
  std::string stem = std::filesystem::path(t.genome_file).filename().string();
  for (const char* suffix : {".json", ".genome"})
    if (stem.ends_with(suffix)) stem.resize(stem.size() - std::string_view(suffix).size());
  return stem;
}

}  // namespace evosig::replay
