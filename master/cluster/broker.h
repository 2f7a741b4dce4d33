// The master's side of the cluster: one ROUTER socket, a registry of workers, credit-based
// dispatch, heartbeats both ways, deadlines, retries and deduplication. It knows tasks and
// results, not NSGA-II: callers Submit tasks and Poll for what has completed.
//
// Reliability (ZeroMQ guide, Paranoid Pirate): a worker silent past its liveness is forgotten and
// its tasks are queued again (a loss, not a failure of the task); a task past its deadline is queued
// again; a result for a task that is no longer outstanding (late, duplicate, unknown) is dropped; a
// task that failed on max_attempts workers, or was lost with max_losses, completes as a failure. Nothing a peer sends
// can crash the master or change a result: malformed frames are counted, logged and dropped.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>
#include <zmq.hpp>

#include "master/cluster/broker_settings.h"
#include "master/cluster/task_evaluator.h"
#include "proto/evaluation.pb.h"
#include "proto/wire.pb.h"

namespace evosig::cluster {

// A connected worker as the status file shows it (read-only view).
struct WorkerView {
  std::string description;  // host:pid
  std::uint32_t capacity = 0;
  std::size_t in_flight = 0;
  double last_heard_seconds = 0;
};

struct BrokerStats {
  std::uint64_t malformed = 0;   // frames dropped as unreadable or misaddressed
  std::uint64_t refused = 0;     // hellos refused (version, build, settings)
  std::uint64_t resent = 0;      // tasks sent again after a loss, timeout or failure
  std::uint64_t duplicates = 0;  // results for tasks no longer outstanding
  std::uint64_t workers_lost = 0;
};

class Broker : public TaskEvaluator {
 public:
  Broker(zmq::context_t& context, BrokerSettings settings);
  ~Broker() override;

  // The endpoint workers should connect to (the bound port resolved, "*" as this host's address).
  const std::string& endpoint() const { return endpoint_; }

  // The task's id must be unique among outstanding tasks.
  void Submit(v1::EvaluationTask task) override;
  // Serves the socket for at most `timeout` (less if something completes) and returns the tasks
  // completed meanwhile, in completion order.
  std::vector<CompletedTask> Poll(std::chrono::milliseconds timeout) override;
  // Tells every known worker to stop (they exit 0).
  void ShutdownWorkers(const std::string& reason);
  // Tells every known worker that a resume will follow (they retry every second until it comes).
  void TellWorkersRestarting(const std::string& reason);

  std::size_t worker_count() const { return workers_.size(); }
  // The connected workers' summed capacity: how many tasks they can hold at once.
  std::size_t worker_slots() const override;
  std::size_t outstanding() const { return tasks_.size(); }
  std::size_t queued() const { return queue_.size(); }
  std::vector<WorkerView> Workers() const;
  const BrokerStats& stats() const { return stats_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Worker {
    std::uint32_t capacity = 1;
    std::vector<std::uint64_t> in_flight;
    Clock::time_point last_heard;
    Clock::time_point last_sent;  // any message counts as a heartbeat to the worker
    bool ready = false;           // in ready_ (has spare credit)
    std::string description;
  };
  struct Task {
    v1::EvaluationTask task;
    std::uint32_t failures = 0;
    std::uint32_t losses = 0;  // workers forgotten while holding it
    std::string last_failure;
    std::string worker;                // routing id holding it, empty while queued
    std::vector<std::string> sent_to;  // only these workers may answer it
    Clock::time_point deadline;
  };

  void Receive(std::vector<CompletedTask>& done);
  void Handle(const std::string& identity, const zmq::message_t& frame, std::vector<CompletedTask>& done);
  void OnHello(const std::string& identity, const v1::Envelope& envelope);
  void OnOutcome(const std::string& identity, v1::TaskOutcome& outcome, std::vector<CompletedTask>& done);
  void Fail(std::uint64_t task_id, const std::string& why, std::vector<CompletedTask>& done);
  void Dispatch();
  void Maintain(std::vector<CompletedTask>& done);
  void Forget(const std::string& identity, const std::string& why, std::vector<CompletedTask>& done);
  bool SendTo(const std::string& identity, const v1::Envelope& envelope);
  void SendToEveryWorkerBeforeClosing(const v1::Envelope& envelope);
  void Release(const std::string& identity, std::uint64_t task_id);
  void MarkReady(const std::string& identity, Worker& worker);

  BrokerSettings settings_;
  zmq::socket_t socket_;
  std::string endpoint_;
  std::unordered_map<std::string, Worker> workers_;
  std::unordered_map<std::uint64_t, Task> tasks_;
  std::deque<std::uint64_t> queue_;  // tasks waiting for a worker
  // Workers with spare credit, round robin: dispatch never scans all workers. May hold identities
  // forgotten since (skipped when met).
  std::deque<std::string> ready_;
  std::vector<CompletedTask> undelivered_;  // completed inside Dispatch (outside a Poll's list)
  Clock::time_point last_scan_;             // of liveness, heartbeats and deadlines
  BrokerStats stats_;
};

}  // namespace evosig::cluster
