// A Job for the scheduler and checkpointer tests: `batches` batches of `size` tasks. Each task's
// genome carries a tag naming (job, batch, position); the fake workers echo it as the result's x,
// so a test can tell whether every result reached the slot it belongs to.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "master/jobs/job.h"

namespace evosig::testing {

class FakeJob : public jobs::Job {
 public:
  FakeJob(int id, std::size_t size, std::uint64_t batches) : id_(id), size_(size), batches_(batches) {}

  static double Tag(int id, std::uint64_t batch, std::size_t position) {
    return id * 10000.0 + static_cast<double>(batch) * 100.0 + static_cast<double>(position);
  }

  std::string key() const override { return "fake/j" + std::to_string(id_); }
  jobs::Stage stage() const override { return jobs::Stage::kEvolution; }
  bool Finished() const override { return completed.size() == batches_; }
  std::vector<jobs::TaskSpec> Batch() override {
    std::vector<jobs::TaskSpec> batch(size_);
    for (std::size_t i = 0; i < size_; ++i) batch[i].genome.add_direct_genes(Tag(id_, batch_number(), i));
    return batch;
  }
  std::uint64_t batch_number() const override { return completed.size(); }
  void Complete(std::vector<v1::EvaluationResult> results) override { completed.push_back(std::move(results)); }
  std::vector<std::unique_ptr<jobs::Job>> FollowUps() override { return std::move(follow_ups); }
  std::uint64_t evaluations_done() const override { return completed.size() * size_; }
  void Save(v1::JobState& state) override {
    state.set_replicate(static_cast<std::uint32_t>(id_));
    state.mutable_evolution()->set_evaluations(evaluations_done());
  }

  std::vector<std::vector<v1::EvaluationResult>> completed;  // every batch's results, as told
  std::vector<std::unique_ptr<jobs::Job>> follow_ups;        // handed over when finished

 private:
  int id_;
  std::size_t size_;
  std::uint64_t batches_;
};

}  // namespace evosig::testing
