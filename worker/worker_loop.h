// `evosig-worker --connect`: a stateless worker. The main thread owns the DEALER socket (hello,
// heartbeats, tasks in, outcomes out, reconnecting when the master goes quiet); one evaluator
// thread runs the simulations, so a long evaluation never silences the heartbeats.
#pragma once

#include <cstdint>
#include <string>

namespace evosig::worker {

struct WorkerOptions {
  std::string endpoint;  // tcp://HOST:PORT of the master's ROUTER
  // The master's rendezvous file (RUN_DIR/master.endpoint): read at every (re)connection, so a
  // master that comes back on another host or port is followed. Overrides `endpoint` when readable.
  std::string endpoint_file;
  std::uint32_t capacity = 2;        // tasks held at once: one evaluating, one queued
  double max_silence_seconds = 600;  // exit when the master has been silent this long
  bool synthetic = false;            // benchmark only: answer at once without simulating
  bool surrogate = false;            // rehearsal only: the surrogate evaluation (common/eval/surrogate.h)
  std::string master_key_file;       // CURVE: the master's public key (DIR/keys/master.pub)
  std::string key_file;              // CURVE: this worker's secret key (from `evosig-worker keygen`)
};

// Exit codes: 0 shutdown (by the master, a signal or master silence), 3 refused by the master.
int RunWorker(const WorkerOptions& options);

}  // namespace evosig::worker
