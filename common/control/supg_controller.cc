#include "common/control/supg_controller.h"

#include <algorithm>

namespace evosig::control {

namespace {
constexpr double kTimerMax = 1.0;
}

SupgController::SupgController(Cppn cppn, const v1::SimulationSettings& settings)
    : cppn_(std::move(cppn)),
      dt_(settings.control_step()),
      s1_range_(settings.s1_range()),
      s2_range_(settings.s2_range()) {
  double out[2];
  for (int leg = 0; leg < kLegs; ++leg) {
    const Point2 p = kServoPositions[leg][0];
    const double in[4] = {p.x, p.y, 0.0, 1.0};
    cppn_.Query(in, out);
    offset_[leg] = (std::clamp(out[1], -1.0, 1.0) + 1.0) / 2.0;
  }
  Reset();
}

void SupgController::Reset() {
  timer_.fill(0.0);
  touchdowns_.Reset();
}

void SupgController::Step(double t, const FootContacts& contacts, JointTargets& targets) {
  const FootContacts touchdown = touchdowns_.Update(contacts);
  double out[2];
  for (int leg = 0; leg < kLegs; ++leg) {
    if (t <= offset_[leg]) {
      targets[leg] = {0.0, 0.0};
      continue;
    }
    if (touchdown[leg]) timer_[leg] = 0.0;
    timer_[leg] = std::min(timer_[leg], kTimerMax);
    for (int joint = 0; joint < 2; ++joint) {
      const Point2 p = kServoPositions[leg][joint];
      const double in[4] = {p.x, p.y, timer_[leg], 1.0};
      cppn_.Query(in, out);
      targets[leg][joint] = std::clamp(out[0], -1.0, 1.0) * (joint == 0 ? s1_range_ : s2_range_);
    }
    timer_[leg] += dt_;
  }
}

}  // namespace evosig::control
