// The simulator's settings: protocol §1 and §3.2 as defaults, any of which a config may override.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "proto/evaluation.pb.h"

namespace evosig::sim {

class InvalidSettings : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Every field present, with the value the protocol gives (docs/protocol.md, docs/fidelity.md).
v1::SimulationSettings DefaultSimulationSettings();

// The defaults with every field that `overrides` has present replaced by its value.
v1::SimulationSettings CompleteSimulationSettings(const v1::SimulationSettings& overrides);

// Throws InvalidSettings naming the field that is missing, non-finite or out of its sane range.
void ValidateSimulationSettings(const v1::SimulationSettings& settings);

// A stable digest of the complete settings (FNV-1a over the fields in tag order), so a master and
// a worker can check they simulate the same thing without comparing protobuf bytes.
std::uint64_t SimulationSettingsHash(const v1::SimulationSettings& settings);

// Number of control steps in one run: the steps at t = 0, dt, 2dt, ... while t < duration (334).
int ControlSteps(const v1::SimulationSettings& settings);

}  // namespace evosig::sim
