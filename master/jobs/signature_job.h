// Stage 3 (protocol §6.3): M mutants of a champion at each mutation intensity, evaluated on the intact
// robot, giving the (f2, f1) points of its evolvability signature (protocol §7).
// Mutant i is one call of the mutation operator on the champion, drawn from the job's stream in
// order (KEEP, the default). With signature.unchanged_mutants REDRAW, a mutant that call left equal to
// the champion is mutated again from the champion, from its own stream (the job seed and i), until
// its genome differs; the calls are recorded (docs/analysis.md, "Unchanged mutants"). The other
// mutants, and the job stream, are the same under both.
#pragma once

#include <functional>
#include <memory>

#include "master/config/context.h"
#include "master/jobs/job.h"

namespace evosig::jobs {

class SignatureJob : public Job {
 public:
  SignatureJob(std::shared_ptr<const config::ExperimentContext> context, v1::Encoding encoding, std::uint32_t replicate,
               v1::Genome champion, v1::EvaluationResult champion_result, bool done = false);

  std::string key() const override;
  Stage stage() const override { return Stage::kSignature; }
  v1::Encoding encoding() const override { return encoding_; }
  bool Finished() const override { return done_; }
  std::vector<TaskSpec> Batch() override;
  std::uint64_t batch_number() const override { return 0; }
  void Complete(std::vector<v1::EvaluationResult> results) override;
  // The champion's outcome (intact robot): a mutant no mutation changed is the champion again.
  std::vector<KnownResult> KnownResults() const override { return {{&champion_, {}, false, &parent_}}; }
  std::uint64_t evaluations_done() const override { return done_ ? size_ : 0; }
  void Save(v1::JobState& state) override;

  // The mutants (intensity-major, in config order), made again from the job's seed at each call:
  // the job keeps no genomes (at the paper's width 100 jobs x 3,000 mutants, ~0.3 GB, would be
  // held from when evolution ends until the run does). Batch() is the same mutants as TaskSpecs.
  std::vector<v1::Genome> Mutants() const;
  // Each mutant's intensity, operator calls (1 under KEEP) and whether its genome is the
  // champion's; made with the job, released once it has completed (and never made when restored done).
  const std::vector<double>& intensities() const { return intensities_; }
  const std::vector<std::uint32_t>& draws() const { return draws_; }
  const std::vector<bool>& unchanged() const { return unchanged_; }
  // The signature.csv row of mutant `i` (the `index`-th at its intensity) with result `r`.
  std::string Row(std::size_t i, std::uint32_t index, const v1::EvaluationResult& r) const;

 private:
  std::shared_ptr<const config::ExperimentContext> context_;
  v1::Encoding encoding_;
  std::uint32_t replicate_;
  v1::Genome champion_;
  v1::EvaluationResult parent_;
  // Calls `each` with every mutant in order (intensity-major), its intensity, calls and whether unchanged.
  void Generate(const std::function<void(v1::Genome&&, double, std::uint32_t, bool)>& each) const;

  std::size_t size_ = 0;             // mutants: intensities x signature.mutants
  std::vector<double> intensities_;  // of each mutant
  std::vector<std::uint32_t> draws_;
  std::vector<bool> unchanged_;
  std::vector<double> predicted_unchanged_;  // per intensity in config order: P(one call changes nothing)
  bool done_ = false;
};

}  // namespace evosig::jobs
