// SUPG (protocol §3.3): 12 single-unit pattern generators, one CPPN queried at each servo position with
// a per-leg timer that restarts on touchdown, after a per-leg start offset.
#pragma once

#include "common/control/controller.h"
#include "common/control/cppn.h"

namespace evosig::control {

class SupgController : public Controller {
 public:
  SupgController(Cppn cppn, const v1::SimulationSettings& settings);
  void Reset() override;
  void Step(double t, const FootContacts& contacts, JointTargets& targets) override;
  double offset(int leg) const { return offset_[leg]; }
  double timer(int leg) const { return timer_[leg]; }

 private:
  Cppn cppn_;
  double dt_, s1_range_, s2_range_;
  std::array<double, kLegs> offset_{};  // seconds during which the leg's targets are 0
  std::array<double, kLegs> timer_{};
  TouchdownDetector touchdowns_;
};

}  // namespace evosig::control
