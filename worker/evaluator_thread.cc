#include "worker/evaluator_thread.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <exception>

#include "common/eval/evaluate.h"
#include "common/eval/surrogate.h"
#include "common/sim/settings.h"
#include "common/util/contact_bits.h"
#include "proto/wire.pb.h"

namespace evosig::worker {
namespace {

v1::TaskOutcome EvaluateOne(const v1::EvaluationTask& task, sim::StartStateCache& cache, EvaluatorMode mode) {
  v1::TaskOutcome outcome;
  const auto start = std::chrono::steady_clock::now();
  try {
    if (mode == EvaluatorMode::kSynthetic) {
      // A plausible living result without simulating, for measuring the master alone.
      auto* r = outcome.mutable_result();
      r->set_task_id(task.task_id());
      const int rows = sim::ControlSteps(task.settings());
      r->set_contact_rows(rows);
      r->set_contact_legs(6);
      r->set_contacts(std::string(util::PackedBytes(static_cast<std::size_t>(rows) * 6), '\0'));
      r->set_y(0.01 * static_cast<double>(task.seed() % 100));
      r->set_forward_displacement(r->y());
    } else if (mode == EvaluatorMode::kSurrogate) {
      *outcome.mutable_result() = eval::SurrogateEvaluate(task);
    } else {
      *outcome.mutable_result() = eval::Evaluate(task, cache);
    }
  } catch (const std::exception& e) {
    outcome.mutable_failure()->set_task_id(task.task_id());
    outcome.mutable_failure()->set_message(e.what());
    spdlog::warn("task {} failed: {}", task.task_id(), e.what());
  }
  outcome.set_wall_seconds(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return outcome;
}

}  // namespace

void RunEvaluator(zmq::context_t& context, const std::atomic<bool>& stop, EvaluatorMode mode) {
  zmq::socket_t pipe(context, zmq::socket_type::pair);
  pipe.connect(kEvaluatorPipe);
  sim::StartStateCache cache;
  while (!stop) {
    zmq::message_t frame;
    if (!pipe.recv(frame)) continue;
    if (frame.size() == 0) break;
    v1::EvaluationTask task;
    v1::TaskOutcome outcome;
    if (!task.ParseFromArray(frame.data(), static_cast<int>(frame.size()))) {
      outcome.mutable_failure()->set_message("the worker could not parse the task");
    } else {
      outcome = EvaluateOne(task, cache, mode);
    }
    if (stop) break;
    const std::string bytes = outcome.SerializeAsString();
    pipe.send(zmq::buffer(bytes), zmq::send_flags::none);
  }
}

}  // namespace evosig::worker
