#include "master/commands/merge_command.h"

#include <fmt/format.h>
#include <google/protobuf/util/message_differencer.h>
#include <spdlog/spdlog.h>

#include <set>

#include "common/eval/surrogate.h"
#include "common/genome/encoding.h"
#include "common/util/atomic_file.h"
#include "master/config/config.h"
#include "master/config/context.h"
#include "master/jobs/results_merge.h"
#include "master/report/report_command.h"

namespace evosig::commands {
namespace {

namespace fs = std::filesystem;

class BadParts : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What must be equal across the parts: everything but the encodings and what never changes a result.
v1::ExperimentConfig Shared(v1::ExperimentConfig config) {
  config.clear_encodings();
  config.clear_name();
  config.clear_cluster();
  config.clear_checkpoint();
  return config;
}

std::string Differences(const v1::ExperimentConfig& a, const v1::ExperimentConfig& b) {
  google::protobuf::util::MessageDifferencer differencer;
  std::string report;
  differencer.ReportDifferencesToString(&report);
  differencer.Compare(a, b);
  return report;
}

v1::ExperimentConfig LoadPart(const fs::path& dir) {
  if (!fs::exists(dir / "config.textproto"))
    throw BadParts(dir.string() + " is not a run directory (no config.textproto)");
  if (!report::RunFinished(dir))
    throw BadParts(dir.string() + " has not finished: finish it (`evosig-master resume`) first");
  return config::LoadConfigFile((dir / "config.textproto").string());
}

// Copies every file of `from` into `to`; a file already there is a collision (two parts ran one job).
void CopyFiles(const fs::path& from, const fs::path& to) {
  if (!fs::exists(from)) return;
  fs::create_directories(to);
  for (const auto& e : fs::directory_iterator(from)) {
    if (!e.is_regular_file()) continue;
    const fs::path target = to / e.path().filename();
    if (fs::exists(target))
      throw BadParts(fmt::format("{} is in two parts (the second: {})", target.filename().string(), e.path().string()));
    fs::copy_file(e.path(), target);
  }
}

v1::ExperimentConfig MergedConfig(const MergeOptions& options, const std::vector<v1::ExperimentConfig>& parts) {
  std::set<int> seen;
  v1::ExperimentConfig merged = parts.front();
  merged.clear_encodings();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string differ = Differences(Shared(parts.front()), Shared(parts[i]));
    if (!differ.empty())
      throw BadParts(fmt::format("{} is not a part of the same experiment as {}: {}", options.parts[i].string(),
                                 options.parts.front().string(), differ));
    for (int e : parts[i].encodings()) {
      if (!seen.insert(e).second)
        throw BadParts(fmt::format("encoding {} is in two parts (the second: {})",
                                   genome::EncodingName(static_cast<v1::Encoding>(e)), options.parts[i].string()));
      merged.add_encodings(static_cast<v1::Encoding>(e));
    }
  }
  if (options.config_file.empty()) return merged;
  v1::ExperimentConfig whole = config::LoadConfigFile(options.config_file);
  if (const std::string differ = Differences(Shared(whole), Shared(merged)); !differ.empty())
    throw BadParts(fmt::format("the parts are not runs of {}: {}", options.config_file, differ));
  std::set<int> wanted(whole.encodings().begin(), whole.encodings().end());
  if (wanted != seen)
    throw BadParts(
        fmt::format("the parts hold {} encodings, {} names {}", seen.size(), options.config_file, wanted.size()));
  merged.mutable_encodings()->CopyFrom(whole.encodings());
  merged.set_name(whole.name());
  *merged.mutable_cluster() = whole.cluster();
  *merged.mutable_checkpoint() = whole.checkpoint();
  return merged;
}

}  // namespace

int MergeCommand(const MergeOptions& options) {
  try {
    if (fs::exists(options.out) && !fs::is_empty(options.out))
      throw BadParts(options.out.string() + " exists and is not empty: merge into a new directory");
    std::vector<v1::ExperimentConfig> parts;
    for (const auto& dir : options.parts) parts.push_back(LoadPart(dir));
    const v1::ExperimentConfig merged = MergedConfig(options, parts);
    fs::create_directories(options.out / "results" / "parts");
    for (const auto& dir : options.parts)
      for (const char* folder : {"parts", "champions", "recovery"})
        CopyFiles(dir / "results" / folder, options.out / "results" / folder);
    if (merged.surrogate())
      util::WriteFileAtomically(options.out / "results" / eval::kSurrogateMarkerFile, eval::kSurrogateMarkerText);
    util::WriteFileAtomically(options.out / "config.textproto", config::ConfigToText(merged));
    jobs::MergeResults(config::ExperimentContext(merged, options.out));
    spdlog::info("merged {} parts ({} encodings x {} replicates) into {}", options.parts.size(),
                 merged.encodings_size(), merged.replicates(), (options.out / "results").string());
  } catch (const BadParts& e) {
    spdlog::error("merge: {}", e.what());
    return 2;
  } catch (const config::InvalidConfig& e) {
    spdlog::error("merge: {}", e.what());
    return 2;
  }
  if (!options.report) return 0;
  return report::ReportCommand(options.out, options.python);
}

}  // namespace evosig::commands
