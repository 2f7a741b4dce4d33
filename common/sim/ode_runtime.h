// ODE's process-wide set-up. Debian's ODE keeps its assertions on and its default error and debug
// handlers abort the process; these handlers turn both into an OdeError exception instead, so a
// blown-up simulation ends one evaluation (as dead, "non-finite") and never the worker.
#pragma once

#include <stdexcept>

namespace evosig::sim {

class OdeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Idempotent: dInitODE2, per-thread collision data for the calling thread, and the handlers.
// Every thread that simulates calls it; ODE's global random seed makes concurrent simulations in
// one process non-deterministic, so evosig runs one simulating thread per process.
void EnsureOdeInitialized();

}  // namespace evosig::sim
