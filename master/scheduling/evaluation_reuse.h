// Exact evaluation reuse: a task whose genome, removed legs and recorded signals equal those of a
// task whose result the job already holds (a parent's outcome, the champion's, or an earlier task
// of the same batch) takes that result instead of a worker's evaluation. This is exact only because
// an evaluation is a pure function of its task when the stepper draws no random numbers
// (dWorldStep): the task seed then changes nothing (tests/sim/determinism_test.cc). QuickStep
// shuffles its constraints with the seed, so under it nothing is reused.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "master/jobs/job.h"
#include "proto/evaluation.pb.h"

namespace evosig::scheduling {

// Whether results may be reused under these settings (the stepper draws no random numbers).
bool ReuseIsExact(const v1::SimulationSettings& settings);

// The canonical bytes of what a result depends on besides the run's simulation settings (the same
// for every task of a run): the genome's deterministic serialization, the removed legs sorted, the
// joint-target flag. Equal bytes mean the worker would compute the identical result.
std::string EvaluationIdentity(const v1::Genome& genome, std::span<const std::uint32_t> removed_legs,
                               bool record_joint_targets);

// Identities to values: a 64-bit hash finds the candidates and the full bytes confirm a match, so
// a hash collision never passes for a hit (it is counted, and the task is evaluated).
class IdentityIndex {
 public:
  using Hash = std::function<std::uint64_t(std::string_view)>;
  explicit IdentityIndex(Hash hash = {});

  // Keeps the first value given for an identity.
  void Insert(std::string identity, std::size_t value);
  std::optional<std::size_t> Find(const std::string& identity);
  std::uint64_t collisions() const { return collisions_; }

 private:
  Hash hash_;
  std::unordered_map<std::uint64_t, std::vector<std::pair<std::string, std::size_t>>> buckets_;
  std::uint64_t collisions_ = 0;
};

// What the scheduler does with each position of a batch.
struct ReusePlan {
  std::vector<std::optional<v1::EvaluationResult>> known;  // taken from the job's known results
  std::vector<std::optional<std::size_t>> copy_of;         // an earlier position with the same identity
  std::uint64_t reused = 0;                                // positions filled without an evaluation
  std::uint64_t collisions = 0;
};

// `have[i]`: position i already has its result (restored from a checkpoint). Known results that
// record a failed evaluation are never reused: a failure is not a property of the genome.
ReusePlan PlanReuse(const std::vector<jobs::TaskSpec>& batch, const std::vector<jobs::KnownResult>& known,
                    const std::vector<bool>& have, const IdentityIndex::Hash& hash = {});

}  // namespace evosig::scheduling
