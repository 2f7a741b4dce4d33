// An in-process TaskEvaluator for the scheduler's and checkpointer's tests: one worker with a
// credit, holding what it was given, with no sockets and no thread. At each Poll a policy chooses
// which held tasks to answer and in what order, so arrival order is the test's to choose. A result
// echoes the genome's tag as x and the task's seed as death_detail; a task whose tag `fails`
// fails, and is given again first in line until it has failed max_attempts times, as the broker does
// (master/cluster/broker.cc, Fail), then completes as a failure.
#pragma once

#include <algorithm>
#include <deque>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/sim/settings.h"
#include "common/util/contact_bits.h"
#include "master/cluster/task_evaluator.h"

namespace evosig::testing {

using Held = std::vector<v1::EvaluationTask>;
// Which held tasks to answer now, in answer order (indices into `held`).
using Policy = std::function<std::vector<std::size_t>(const Held& held)>;

inline double TagOf(const v1::EvaluationTask& task) { return task.genome().direct_genes(0); }

class FakeEvaluator : public cluster::TaskEvaluator {
 public:
  explicit FakeEvaluator(Policy policy, std::function<bool(double)> fails = {}, std::uint32_t max_attempts = 3,
                         std::size_t credit = 64)
      : policy_(std::move(policy)), fails_(std::move(fails)), max_attempts_(max_attempts), credit_(credit) {}

  void Submit(v1::EvaluationTask task) override { queue_.push_back(std::move(task)); }

  std::vector<cluster::CompletedTask> Poll(std::chrono::milliseconds) override {
    while (held_.size() < credit_ && !queue_.empty()) {
      received_tags_.push_back(TagOf(queue_.front()));
      held_.push_back(std::move(queue_.front()));
      queue_.pop_front();
    }
    most_held_ = std::max(most_held_, held_.size());
    std::vector<cluster::CompletedTask> done;
    std::vector<bool> answered(held_.size(), false);
    for (std::size_t i : policy_(held_)) {
      answered[i] = true;
      Answer(held_[i], done);
    }
    Held rest;
    for (std::size_t i = 0; i < held_.size(); ++i)
      if (!answered[i]) rest.push_back(std::move(held_[i]));
    held_ = std::move(rest);
    return done;
  }

  std::size_t worker_slots() const override { return credit_; }

  std::size_t most_held() const { return most_held_; }
  std::size_t received() const { return received_tags_.size(); }
  // The tags of the tasks received, in the order they arrived.
  const std::vector<double>& received_tags() const { return received_tags_; }

 private:
  void Answer(const v1::EvaluationTask& task, std::vector<cluster::CompletedTask>& done) {
    cluster::CompletedTask c;
    c.task_id = task.task_id();
    if (fails_ && fails_(TagOf(task))) {
      const std::string why = "fake failure of tag " + std::to_string(TagOf(task));
      if (++failures_[task.task_id()] < max_attempts_) {
        queue_.push_front(task);  // first in line: its run is waiting for it
        return;
      }
      c.failure = "failed on " + std::to_string(max_attempts_) + " attempts; last: " + why;
      done.push_back(std::move(c));
      return;
    }
    const auto rows = static_cast<std::uint32_t>(sim::ControlSteps(task.settings()));
    c.ok = true;
    c.result.set_task_id(task.task_id());
    c.result.set_x(TagOf(task));
    c.result.set_death_detail(std::to_string(task.seed()));
    c.result.set_contact_rows(rows);
    c.result.set_contact_legs(6);
    c.result.set_contacts(std::string(util::PackedBytes(rows * 6ULL), '\0'));
    done.push_back(std::move(c));
  }

  Policy policy_;
  std::function<bool(double)> fails_;
  std::uint32_t max_attempts_;
  std::size_t credit_;
  std::deque<v1::EvaluationTask> queue_;
  Held held_;
  std::map<std::uint64_t, std::uint32_t> failures_;
  std::size_t most_held_ = 0;
  std::vector<double> received_tags_;
};

}  // namespace evosig::testing
