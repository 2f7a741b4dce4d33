// One ODE world holding one hexapod (protocol §1): the bodies, the 18 hinge servos, the ground and the
// contact rules. A world is built fresh in the build pose for every evaluation and then given the
// settled start state, so nothing of one evaluation (ODE's geom lists, warm data) leaks into the next.
#pragma once

#include <ode/ode.h>

#include <array>
#include <vector>

#include "common/control/layout.h"
#include "proto/evaluation.pb.h"

namespace evosig::sim {

inline constexpr int kJointsPerLeg = 3;
// The torso, then coxa, femur and tibia of each leg (in leg order): what a trace shows.
inline constexpr int kTracedBodies = 1 + control::kLegs * kJointsPerLeg;

struct BodyPose {
  std::array<double, 3> position;
  std::array<double, 4> quaternion;  // ODE order (w, x, y, z)
};

struct BodyState {
  std::array<double, 3> position;
  std::array<double, 4> quaternion;  // ODE order (w, x, y, z)
  std::array<double, 3> linear_velocity;
  std::array<double, 3> angular_velocity;
};

// Everything that differs between a settled robot and a freshly built one.
struct RobotState {
  std::vector<BodyState> bodies;     // torso, then (coxa, femur, tibia) of each present leg
  control::FootContacts contacts{};  // feet touching the ground in the last step
  // Previous-step angle minus current angle of every joint when captured. A robdyn clone's servo
  // offset is the settled robot's AMotor angle, which is the angle at the start of its last step,
  // so with SERVO_ANGLE_PREVIOUS_STEP every reading of a world restored from this state carries it.
  std::array<std::array<double, 3>, control::kLegs> servo_angle_bias{};
};

struct StepOutcome {
  control::FootContacts feet{};
  bool torso_touched_ground = false;
  bool legs_touched = false;
  bool finite = true;  // false: a non-finite or runaway value after the step
};

// Wall time spent inside ODE, for the benchmark; summed over steps.
struct PhysicsTimers {
  double collision_seconds = 0;
  double step_seconds = 0;
};

class HexapodWorld {
 public:
  // `settings` must be complete and valid; `removed_legs` lists legs that are not built (§1.6).
  HexapodWorld(const v1::SimulationSettings& settings, const std::vector<int>& removed_legs);
  ~HexapodWorld();
  HexapodWorld(const HexapodWorld&) = delete;
  HexapodWorld& operator=(const HexapodWorld&) = delete;

  bool has_leg(int leg) const { return legs_[leg].present; }
  RobotState Capture(const control::FootContacts& contacts) const;
  // Also forgets the previous-step angles, and takes the state's servo_angle_bias (previous-step
  // servo angle only); `at_rest` restores positions and orientations with zero velocities.
  void Restore(const RobotState& state, bool at_rest = false);

  // One physics step of length dt: servo velocities toward the targets (s3 = −s2), collisions,
  // then the configured stepper. Targets of removed legs are ignored. With SERVO_ANGLE_PREVIOUS_STEP
  // the servo law reads each joint's angle as it was at the start of the previous step (robdyn's
  // AMotor angle, which ODE refreshes only inside dWorldStep); on the first step of a new or
  // restored world there is no previous step and the current angle stands in for it.
  StepOutcome Step(const control::JointTargets& targets, double dt);

  // Optional: when set, the time spent in collision detection and in the stepper is added to it.
  void set_timers(PhysicsTimers* timers) { timers_ = timers; }

  std::array<double, 3> TorsoPosition() const;
  std::array<double, 4> TorsoQuaternion() const;
  // Every body in kTracedBodies order; NaN for the segments of removed legs.
  std::array<BodyPose, kTracedBodies> BodyPoses() const;
  // Current angle of joint (0 = s1, 1 = s2, 2 = s3) of a present leg, radians from the build pose.
  double JointAngle(int leg, int joint) const { return dJointGetHingeAngle(legs_[leg].joints[joint]); }

 private:
  struct Leg {
    bool present = false;
    std::array<dBodyID, kJointsPerLeg> bodies{};
    std::array<dGeomID, kJointsPerLeg> geoms{};
    std::array<dJointID, kJointsPerLeg> joints{};
    std::array<double, kJointsPerLeg> bounding_radius{};
  };

  void BuildTorso();
  void BuildLeg(int leg);
  void DriveServos(const control::JointTargets& targets);
  void CollideWithGround(StepOutcome& outcome);
  bool LegsTouch() const;
  bool StateIsSane() const;

  const v1::SimulationSettings& settings_;
  dWorldID world_ = nullptr;
  dGeomID ground_ = nullptr;
  dJointGroupID contact_group_ = nullptr;
  dBodyID torso_ = nullptr;
  dGeomID torso_geom_ = nullptr;
  std::array<Leg, control::kLegs> legs_{};
  std::vector<dBodyID> bodies_;  // the order of RobotState::bodies
  std::vector<dContact> contact_buffer_;
  std::array<std::array<double, kJointsPerLeg>, control::kLegs> previous_angles_{};
  bool previous_angles_valid_ = false;
  std::array<std::array<double, kJointsPerLeg>, control::kLegs> angle_bias_{};
  PhysicsTimers* timers_ = nullptr;
};

}  // namespace evosig::sim
