// What the scheduler needs of whatever evaluates its tasks, and nothing more: submit a task, poll
// for completions, know how many tasks fit at once (pagmo's batch fitness evaluator is the model).
// The Broker is the implementation over ZeroMQ; the scheduler's unit tests use one in process.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "proto/evaluation.pb.h"

namespace evosig::cluster {

struct CompletedTask {
  std::uint64_t task_id = 0;
  bool ok = false;
  v1::EvaluationResult result;  // when ok
  std::string failure;          // when !ok: why it failed on every attempt
};

class TaskEvaluator {
 public:
  virtual ~TaskEvaluator() = default;
  // The task's id must be unique among outstanding tasks. Every task completes once, as a result or
  // as a failure; retries are the evaluator's business.
  virtual void Submit(v1::EvaluationTask task) = 0;
  // Waits for at most `timeout` (less if something completes) and returns the tasks completed
  // meanwhile, in completion order.
  virtual std::vector<CompletedTask> Poll(std::chrono::milliseconds timeout) = 0;
  // How many tasks the workers can hold at once now (the scheduler's admission window grows with it).
  virtual std::size_t worker_slots() const = 0;
};

}  // namespace evosig::cluster
