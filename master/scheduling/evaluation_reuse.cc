#include "master/scheduling/evaluation_reuse.h"

#include <algorithm>
#include <functional>

#include "common/genome/genome_identity.h"

namespace evosig::scheduling {

bool ReuseIsExact(const v1::SimulationSettings& settings) { return settings.stepper() == v1::STEPPER_WORLD_STEP; }

std::string EvaluationIdentity(const v1::Genome& genome, std::span<const std::uint32_t> removed_legs,
                               bool record_joint_targets) {
  const std::string bytes = genome::GenomeIdentity(genome);
  std::vector<std::uint32_t> legs(removed_legs.begin(), removed_legs.end());
  std::sort(legs.begin(), legs.end());
  // The genome's length first, so no genome's bytes can run into the legs'.
  std::string identity = std::to_string(bytes.size());
  identity.append(":").append(bytes).append("|legs");
  for (auto leg : legs) identity.append(" ").append(std::to_string(leg));
  identity.append(record_joint_targets ? "|targets" : "|no-targets");
  return identity;
}

IdentityIndex::IdentityIndex(Hash hash) : hash_(std::move(hash)) {
  // In memory only, never stored: the standard library's hash (8 bytes a step) is stable enough.
  if (!hash_)
    hash_ = [](std::string_view bytes) { return static_cast<std::uint64_t>(std::hash<std::string_view>{}(bytes)); };
}

void IdentityIndex::Insert(std::string identity, std::size_t value) {
  auto& bucket = buckets_[hash_(identity)];
  for (const auto& [bytes, ignored] : bucket)
    if (bytes == identity) return;
  bucket.emplace_back(std::move(identity), value);
}

std::optional<std::size_t> IdentityIndex::Find(const std::string& identity) {
  auto bucket = buckets_.find(hash_(identity));
  if (bucket == buckets_.end()) return std::nullopt;
  for (const auto& [bytes, value] : bucket->second)
    if (bytes == identity) return value;
  ++collisions_;
  return std::nullopt;
}

ReusePlan PlanReuse(const std::vector<jobs::TaskSpec>& batch, const std::vector<jobs::KnownResult>& known,
                    const std::vector<bool>& have, const IdentityIndex::Hash& hash) {
  IdentityIndex known_index(hash);
  for (std::size_t k = 0; k < known.size(); ++k) {
    if (known[k].result->death_reason() == v1::DEATH_REASON_EVALUATION_FAILED) continue;
    known_index.Insert(EvaluationIdentity(*known[k].genome, known[k].removed_legs, known[k].record_joint_targets), k);
  }
  IdentityIndex batch_index(hash);
  ReusePlan plan;
  plan.known.resize(batch.size());
  plan.copy_of.resize(batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i) {
    std::string identity = EvaluationIdentity(batch[i].genome, batch[i].removed_legs, batch[i].record_joint_targets);
    if (have[i]) {
      batch_index.Insert(std::move(identity), i);
      continue;
    }
    if (auto k = known_index.Find(identity)) {
      plan.known[i] = *known[*k].result;
      ++plan.reused;
    } else if (auto first = batch_index.Find(identity)) {
      plan.copy_of[i] = *first;
      ++plan.reused;
    } else {
      batch_index.Insert(std::move(identity), i);
    }
  }
  plan.collisions = known_index.collisions() + batch_index.collisions();
  return plan;
}

}  // namespace evosig::scheduling
