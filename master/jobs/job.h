// A job is one run of one stage (the evolution of one encoding and replicate, the signature of
// one champion, one damage scenario's recovery). It hands out batches of genomes to evaluate and
// is told all their results at once, in batch order, so nothing it computes depends on the
// order results arrive in. The Scheduler runs every job concurrently over the cluster.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "proto/checkpoint.pb.h"
#include "proto/evaluation.pb.h"
#include "proto/genome.pb.h"

namespace evosig::jobs {

// The stages of an experiment (protocol §6), in the order the progress line lists them.
enum class Stage { kEvolution, kGait, kSignature, kRecovery };
inline constexpr Stage kStages[] = {Stage::kEvolution, Stage::kGait, Stage::kSignature, Stage::kRecovery};
inline const char* StageName(Stage stage) {
  switch (stage) {
    case Stage::kEvolution:
      return "evolution";
    case Stage::kGait:
      return "gait";
    case Stage::kSignature:
      return "signature";
    case Stage::kRecovery:
      return "recovery";
  }
  return "unknown";
}
inline bool StageFromName(const std::string& name, Stage& stage) {
  for (const Stage s : kStages)
    if (name == StageName(s)) {
      stage = s;
      return true;
    }
  return false;
}
// Stages that run NSGA-II generation after generation.
inline bool IsGenerational(Stage stage) { return stage == Stage::kEvolution || stage == Stage::kRecovery; }

struct TaskSpec {
  v1::Genome genome;
  std::vector<std::uint32_t> removed_legs;
  bool record_joint_targets = false;
};

// A result the job already holds for a task it may hand out again (a parent's outcome, the
// champion's): the scheduler reuses it instead of evaluating (master/scheduling/evaluation_reuse.h).
// The pointers stay valid until the job's next Complete.
struct KnownResult {
  const v1::Genome* genome = nullptr;
  std::vector<std::uint32_t> removed_legs;
  bool record_joint_targets = false;
  const v1::EvaluationResult* result = nullptr;
};

class Job {
 public:
  virtual ~Job() = default;
  // A stable name, e.g. "evolution/supg/r03"; also the key of the job's random streams.
  virtual std::string key() const = 0;
  virtual Stage stage() const = 0;
  // The encoding evolved or analysed (for the evaluation tallies); none for jobs of tests.
  virtual v1::Encoding encoding() const { return v1::ENCODING_UNSPECIFIED; }
  virtual bool Finished() const = 0;
  // The batch to evaluate now; the same batch until Complete. Its number (e.g. the generation)
  // keys the tasks' ODE seeds.
  virtual std::vector<TaskSpec> Batch() = 0;
  virtual std::uint64_t batch_number() const = 0;
  virtual void Complete(std::vector<v1::EvaluationResult> results) = 0;
  // Results of tasks this job may ask for again, each exactly as a worker returned it.
  virtual std::vector<KnownResult> KnownResults() const { return {}; }
  // Jobs that start once this one has finished (the signature and recoveries of a champion).
  virtual std::vector<std::unique_ptr<Job>> FollowUps() { return {}; }
  virtual std::uint64_t evaluations_done() const = 0;
  // Everything needed to rebuild the job (RestoreJob in job_restore.h); makes its rows durable
  // first, so the recorded part-file sizes are on disk.
  virtual void Save(v1::JobState& state) = 0;
};

}  // namespace evosig::jobs
