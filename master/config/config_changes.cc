#include "master/config/config_changes.h"

#include <google/protobuf/util/field_comparator.h>
#include <google/protobuf/util/message_differencer.h>

#include "master/config/config.h"

namespace evosig::config {
namespace {

using google::protobuf::util::MessageDifferencer;

// Collects the path of every differing field, e.g. "evolution.generations".
class PathCollector : public MessageDifferencer::Reporter {
 public:
  void ReportAdded(const google::protobuf::Message&, const google::protobuf::Message&,
                   const std::vector<MessageDifferencer::SpecificField>& path) override {
    Add(path);
  }
  void ReportDeleted(const google::protobuf::Message&, const google::protobuf::Message&,
                     const std::vector<MessageDifferencer::SpecificField>& path) override {
    Add(path);
  }
  void ReportModified(const google::protobuf::Message&, const google::protobuf::Message&,
                      const std::vector<MessageDifferencer::SpecificField>& path) override {
    Add(path);
  }
  std::vector<std::string> paths;

 private:
  void Add(const std::vector<MessageDifferencer::SpecificField>& path) {
    std::string p;
    for (const auto& f : path) {
      if (!f.field) continue;
      if (!p.empty()) p += ".";
      p += f.field->name();
    }
    if (paths.empty() || paths.back() != p) paths.push_back(p);
  }
};

bool StageHasFinishedRun(const v1::Checkpoint& checkpoint, v1::JobState::KindCase kind, std::uint32_t generations) {
  for (const auto& job : checkpoint.jobs()) {
    if (job.kind_case() != kind) continue;
    const auto& algorithm = kind == v1::JobState::kEvolution ? job.evolution().algorithm() : job.recovery().algorithm();
    if (algorithm.generation() >= generations) return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> ResumeConfigChanges(const v1::Checkpoint& checkpoint, const v1::ExperimentConfig& wanted) {
  v1::ExperimentConfig saved = checkpoint.config();
  // A run checkpointed before signature.unchanged_mutants existed made its mutants as KEEP does.
  if (!saved.signature().has_unchanged_mutants())
    saved.mutable_signature()->set_unchanged_mutants(v1::UNCHANGED_MUTANTS_KEEP);
  MessageDifferencer differencer;
  PathCollector collector;
  differencer.ReportDifferencesTo(&collector);
  differencer.Compare(saved, wanted);
  for (const auto& path : collector.paths) {
    if (path.rfind("cluster", 0) == 0 || path.rfind("checkpoint", 0) == 0 || path == "name") continue;
    if (path == "evolution.generations" && wanted.evolution().generations() > saved.evolution().generations() &&
        !StageHasFinishedRun(checkpoint, v1::JobState::kEvolution, saved.evolution().generations()))
      continue;
    if (path == "recovery.generations" && wanted.recovery().generations() > saved.recovery().generations() &&
        !StageHasFinishedRun(checkpoint, v1::JobState::kRecovery, saved.recovery().generations()))
      continue;
    throw InvalidConfig("resume refuses a changed config: '" + path +
                        "' differs from the checkpoint's, and only cluster.*, checkpoint.*, name, and more "
                        "generations for a stage none of whose runs has finished may change");
  }
  return collector.paths;
}

}  // namespace evosig::config
