// The worker's evaluator: takes serialized EvaluationTasks from an inproc pipe, evaluates them one
// after another and sends back serialized TaskOutcomes. Any exception becomes a TaskFailure.
#pragma once

#include <atomic>
#include <string>
#include <zmq.hpp>

namespace evosig::worker {

inline constexpr const char* kEvaluatorPipe = "inproc://evaluator";

enum class EvaluatorMode {
  kPhysics,    // the ODE hexapod (common/eval/evaluate.h)
  kSurrogate,  // rehearsals: a deterministic made-up outcome per genome (common/eval/surrogate.h)
  kSynthetic,  // benchmarks of the master alone: one fixed living result, at once
};

// Runs until an empty frame arrives or `stop` is set (checked between tasks).
void RunEvaluator(zmq::context_t& context, const std::atomic<bool>& stop, EvaluatorMode mode);

}  // namespace evosig::worker
