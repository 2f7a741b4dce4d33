// One controller interface for the five encodings: a genome is developed once into a Controller,
// which is then stepped every control step with the foot contacts of the previous physics step.
#pragma once

#include <memory>

#include "common/control/layout.h"
#include "common/genome/encoding.h"
#include "proto/evaluation.pb.h"
#include "proto/genome.pb.h"

namespace evosig::control {

class Controller {
 public:
  virtual ~Controller() = default;
  // Back to the state at t = 0; called before every evaluation.
  virtual void Reset() = 0;
  // Joint targets (radians) for the control step at time t. `contacts` are the foot contacts of
  // the previous physics step (at t = 0: those of the settled start pose).
  virtual void Step(double t, const FootContacts& contacts, JointTargets& targets) = 0;
};

// Develops a genome that passed ValidateGenome; `settings` must be complete.
std::unique_ptr<Controller> Develop(const v1::Genome& genome, const v1::SimulationSettings& settings);

// A new encoding is one controller (a class implementing Controller and a factory that develops a
// genome into it) plus this one call: its traits (name, genome kind, CPPN ports and activation
// functions; common/genome/encoding.h) and its factory. Genome validation, random genomes, variation
// and evaluation then handle it. Call before any evaluation starts (not thread-safe); throws if the
// number or name is taken. The five built-in encodings sit in the tables of encoding.cc and develop.cc.
using ControllerFactory = std::unique_ptr<Controller> (*)(const v1::Genome&, const v1::SimulationSettings&);
void RegisterEncoding(const genome::EncodingTraits& traits, ControllerFactory develop);

// Tracks touchdown edges (no contact -> contact) of the six feet. The first observation only sets
// the baseline, so feet already down in the start pose do not count as touching down.
class TouchdownDetector {
 public:
  void Reset() { primed_ = false; }
  FootContacts Update(const FootContacts& contacts) {
    FootContacts edges{};
    if (primed_)
      for (int leg = 0; leg < kLegs; ++leg) edges[leg] = contacts[leg] && !last_[leg];
    last_ = contacts;
    primed_ = true;
    return edges;
  }

 private:
  FootContacts last_{};
  bool primed_ = false;
};

}  // namespace evosig::control
