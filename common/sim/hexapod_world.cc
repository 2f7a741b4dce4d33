#include "common/sim/hexapod_world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

namespace evosig::sim {
namespace {

constexpr double kPi = std::numbers::pi;

struct HipLayout {
  double x, y, angle;  // hip anchor relative to the torso centre, leg direction from +y
};
constexpr std::array<HipLayout, control::kLegs> kHips = {{
    {+0.06, +0.12, 3 * kPi / 8},
    {+0.10, 0.0, kPi / 2},
    {+0.06, -0.12, 5 * kPi / 8},
    {-0.06, -0.12, -5 * kPi / 8},
    {-0.10, 0.0, -kPi / 2},
    {-0.06, +0.12, -3 * kPi / 8},
}};

// A position sanity bound: far beyond anything a 5 s walk reaches, well inside ODE's collision limits.
constexpr double kMaxCoordinate = 1e3;
constexpr double kMaxSpeed = 1e4;
// The original servo zeroes commands below this (avoids creeping on a held target).
constexpr double kServoDeadZone = 1e-5;

dGeomID MakeCapsule(dWorldID world, dBodyID& body, double mass, double radius, double length, const dVector3 centre,
                    const dVector3 axis) {
  body = dBodyCreate(world);
  // ODE's capsule length excludes the two hemispherical caps; the protocol's includes them.
  const double cylinder = length - 2 * radius;
  dMass m;
  dMassSetCapsuleTotal(&m, mass, 3, radius, cylinder);
  dBodySetMass(body, &m);
  dBodySetPosition(body, centre[0], centre[1], centre[2]);
  dMatrix3 r;
  dRFromZAxis(r, axis[0], axis[1], axis[2]);
  dBodySetRotation(body, r);
  dGeomID geom = dCreateCapsule(nullptr, radius, cylinder);
  dGeomSetBody(geom, body);
  return geom;
}

dJointID MakeServo(dWorldID world, dBodyID parent, dBodyID child, const dVector3 anchor, const dVector3 axis,
                   const v1::SimulationSettings& s) {
  dJointID j = dJointCreateHinge(world, nullptr);
  dJointAttach(j, parent, child);
  dJointSetHingeAnchor(j, anchor[0], anchor[1], anchor[2]);
  dJointSetHingeAxis(j, axis[0], axis[1], axis[2]);
  dJointSetHingeParam(j, dParamLoStop, -s.joint_stop());
  dJointSetHingeParam(j, dParamHiStop, s.joint_stop());
  // The hinge's own motor is the servo: one extra constraint row instead of an AMotor's three.
  dJointSetHingeParam(j, dParamFMax, s.servo_max_torque());
  dJointSetHingeParam(j, dParamVel, 0.0);
  return j;
}

bool Finite3(const dReal* v, double bound) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(v[i]) || std::abs(v[i]) > bound) return false;
  return true;
}

}  // namespace

HexapodWorld::HexapodWorld(const v1::SimulationSettings& settings, const std::vector<int>& removed_legs)
    : settings_(settings) {
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0, 0, settings.gravity());
  dWorldSetContactMaxCorrectingVel(world_, settings.contact_max_correcting_vel());
  dWorldSetQuickStepNumIterations(world_, static_cast<int>(settings.quickstep_iterations()));
  // World ERP and CFM stay at ODE's defaults (protocol §1.3).
  ground_ = dCreatePlane(nullptr, 0, 0, 1, 0);
  contact_group_ = dJointGroupCreate(0);
  contact_buffer_.resize(settings.max_contacts_per_pair());
  for (int leg = 0; leg < control::kLegs; ++leg) legs_[leg].present = true;
  for (int leg : removed_legs) legs_[leg].present = false;
  BuildTorso();
  for (int leg = 0; leg < control::kLegs; ++leg)
    if (legs_[leg].present) BuildLeg(leg);
}

HexapodWorld::~HexapodWorld() {
  dJointGroupDestroy(contact_group_);
  for (auto& leg : legs_)
    for (dGeomID g : leg.geoms)
      if (g) dGeomDestroy(g);
  dGeomDestroy(torso_geom_);
  dGeomDestroy(ground_);
  dWorldDestroy(world_);  // also destroys the bodies and joints
}

void HexapodWorld::BuildTorso() {
  const auto& s = settings_;
  torso_ = dBodyCreate(world_);
  dMass m;
  dMassSetBoxTotal(&m, s.torso_mass(), s.torso_size_x(), s.torso_size_y(), s.torso_size_z());
  dBodySetMass(torso_, &m);
  dBodySetPosition(torso_, 0, 0, s.initial_torso_height());
  torso_geom_ = dCreateBox(nullptr, s.torso_size_x(), s.torso_size_y(), s.torso_size_z());
  dGeomSetBody(torso_geom_, torso_);
  bodies_.push_back(torso_);
}

void HexapodWorld::BuildLeg(int index) {
  const auto& s = settings_;
  Leg& leg = legs_[index];
  const HipLayout& hip = kHips[index];
  const double z = s.initial_torso_height();  // hips sit at the torso's mid height
  const dVector3 d = {std::sin(hip.angle), std::cos(hip.angle), 0};
  const dVector3 hinge_axis = {std::cos(hip.angle), -std::sin(hip.angle), 0};
  const dVector3 vertical = {0, 0, 1};
  auto along = [&](double reach, double dz, dVector3 out) {
    out[0] = hip.x + reach * d[0];
    out[1] = hip.y + reach * d[1];
    out[2] = z + dz;
  };
  const double knee = s.coxa_length() + s.femur_length();
  dVector3 coxa_centre, femur_centre, tibia_centre, hip_anchor, s2_anchor, s3_anchor;
  along(s.coxa_length() / 2, 0, coxa_centre);
  along(s.coxa_length() + s.femur_length() / 2, 0, femur_centre);
  along(knee, -s.tibia_length() / 2, tibia_centre);
  along(0, 0, hip_anchor);
  along(s.coxa_length(), 0, s2_anchor);
  along(knee, 0, s3_anchor);

  leg.geoms[0] = MakeCapsule(world_, leg.bodies[0], s.coxa_mass(), s.coxa_radius(), s.coxa_length(), coxa_centre, d);
  leg.geoms[1] =
      MakeCapsule(world_, leg.bodies[1], s.femur_mass(), s.femur_radius(), s.femur_length(), femur_centre, d);
  leg.geoms[2] =
      MakeCapsule(world_, leg.bodies[2], s.tibia_mass(), s.tibia_radius(), s.tibia_length(), tibia_centre, vertical);
  leg.bounding_radius = {s.coxa_length() / 2, s.femur_length() / 2, s.tibia_length() / 2};
  leg.joints[0] = MakeServo(world_, torso_, leg.bodies[0], hip_anchor, vertical, s);
  leg.joints[1] = MakeServo(world_, leg.bodies[0], leg.bodies[1], s2_anchor, hinge_axis, s);
  leg.joints[2] = MakeServo(world_, leg.bodies[1], leg.bodies[2], s3_anchor, hinge_axis, s);
  for (dBodyID b : leg.bodies) bodies_.push_back(b);
}

RobotState HexapodWorld::Capture(const control::FootContacts& contacts) const {
  RobotState state;
  state.contacts = contacts;
  for (dBodyID b : bodies_) {
    BodyState bs;
    const dReal* p = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    bs.position = {p[0], p[1], p[2]};
    bs.quaternion = {q[0], q[1], q[2], q[3]};
    bs.linear_velocity = {v[0], v[1], v[2]};
    bs.angular_velocity = {w[0], w[1], w[2]};
    state.bodies.push_back(bs);
  }
  if (previous_angles_valid_)
    for (int leg = 0; leg < control::kLegs; ++leg)
      if (legs_[leg].present)
        for (int j = 0; j < kJointsPerLeg; ++j)
          state.servo_angle_bias[leg][j] = previous_angles_[leg][j] - dJointGetHingeAngle(legs_[leg].joints[j]);
  return state;
}

void HexapodWorld::Restore(const RobotState& state, bool at_rest) {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const BodyState& bs = state.bodies[i];
    dBodyID b = bodies_[i];
    dBodySetPosition(b, bs.position[0], bs.position[1], bs.position[2]);
    // dBodySetQuaternion normalises; the captured quaternion already is, so this is exact in practice.
    dQuaternion q = {bs.quaternion[0], bs.quaternion[1], bs.quaternion[2], bs.quaternion[3]};
    dBodySetQuaternion(b, q);
    if (at_rest) {
      dBodySetLinearVel(b, 0, 0, 0);
      dBodySetAngularVel(b, 0, 0, 0);
    } else {
      dBodySetLinearVel(b, bs.linear_velocity[0], bs.linear_velocity[1], bs.linear_velocity[2]);
      dBodySetAngularVel(b, bs.angular_velocity[0], bs.angular_velocity[1], bs.angular_velocity[2]);
    }
  }
  previous_angles_valid_ = false;
  angle_bias_ =
      settings_.servo_angle() == v1::SERVO_ANGLE_PREVIOUS_STEP ? state.servo_angle_bias : decltype(angle_bias_){};
}

void HexapodWorld::DriveServos(const control::JointTargets& targets) {
  const double gain = settings_.servo_gain();
  const double max_velocity = settings_.servo_max_velocity();
  const bool stale = settings_.servo_angle() == v1::SERVO_ANGLE_PREVIOUS_STEP && previous_angles_valid_;
  for (int index = 0; index < control::kLegs; ++index) {
    const Leg& leg = legs_[index];
    if (!leg.present) continue;
    // s3 = −s2 keeps the tibia vertical.
    const std::array<double, kJointsPerLeg> target = {targets[index][0], targets[index][1], -targets[index][1]};
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const double now = dJointGetHingeAngle(leg.joints[j]);
      const double angle = (stale ? previous_angles_[index][j] : now) + angle_bias_[index][j];
      previous_angles_[index][j] = now;
      double velocity = gain * (target[j] - angle);
      velocity = std::clamp(velocity, -max_velocity, max_velocity);
      if (!std::isfinite(velocity) || std::abs(velocity) < kServoDeadZone) velocity = 0.0;
      dJointSetHingeParam(leg.joints[j], dParamVel, velocity);
    }
  }
  previous_angles_valid_ = true;
}

void HexapodWorld::CollideWithGround(StepOutcome& outcome) {
  const auto& s = settings_;
  const int max_contacts = static_cast<int>(contact_buffer_.size());
  auto collide = [&](dGeomID geom) {
    const int n = dCollide(ground_, geom, max_contacts, &contact_buffer_[0].geom, sizeof(dContact));
    for (int i = 0; i < n; ++i) {
      dContact& c = contact_buffer_[i];
      c.surface.mode = dContactSlip1 | dContactSlip2 | dContactSoftERP | dContactSoftCFM | dContactApprox1;
      c.surface.mu = s.friction_mu();
      c.surface.slip1 = s.slip();
      c.surface.slip2 = s.slip();
      c.surface.soft_erp = s.soft_erp();
      c.surface.soft_cfm = s.soft_cfm();
      dJointID joint = dJointCreateContact(world_, contact_group_, &c);
      // The normal's sign follows the (g1, g2) order dCollide chose; attach in that order.
      dJointAttach(joint, dGeomGetBody(c.geom.g1), dGeomGetBody(c.geom.g2));
    }
    return n > 0;
  };
  outcome.torso_touched_ground = collide(torso_geom_);
  for (int index = 0; index < control::kLegs; ++index) {
    Leg& leg = legs_[index];
    if (!leg.present) continue;
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const bool touching = collide(leg.geoms[j]);
      if (j == 2) outcome.feet[index] = touching;
    }
  }
}

bool HexapodWorld::LegsTouch() const {
  dContactGeom scratch;
  for (int a = 0; a < control::kLegs; ++a) {
    if (!legs_[a].present) continue;
    for (int b = a + 1; b < control::kLegs; ++b) {
      if (!legs_[b].present) continue;
      for (int i = 0; i < kJointsPerLeg; ++i)
        for (int j = 0; j < kJointsPerLeg; ++j) {
          // Bounding spheres first: most segment pairs are far apart.
          const dReal* p = dBodyGetPosition(legs_[a].bodies[i]);
          const dReal* q = dBodyGetPosition(legs_[b].bodies[j]);
          const double r = legs_[a].bounding_radius[i] + legs_[b].bounding_radius[j];
          const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
          if (dx * dx + dy * dy + dz * dz > r * r) continue;
          if (dCollide(legs_[a].geoms[i], legs_[b].geoms[j], 1, &scratch, sizeof scratch) > 0) return true;
        }
    }
  }
  return false;
}

bool HexapodWorld::StateIsSane() const {
  for (dBodyID b : bodies_) {
    if (!Finite3(dBodyGetPosition(b), kMaxCoordinate)) return false;
    if (!Finite3(dBodyGetLinearVel(b), kMaxSpeed)) return false;
    if (!Finite3(dBodyGetAngularVel(b), kMaxSpeed)) return false;
  }
  return true;
}

StepOutcome HexapodWorld::Step(const control::JointTargets& targets, double dt) {
  using Clock = std::chrono::steady_clock;
  StepOutcome outcome;
  DriveServos(targets);
  const auto t0 = timers_ ? Clock::now() : Clock::time_point{};
  CollideWithGround(outcome);
  outcome.legs_touched = LegsTouch();
  const auto t1 = timers_ ? Clock::now() : Clock::time_point{};
  if (settings_.stepper() == v1::STEPPER_QUICK_STEP)
    dWorldQuickStep(world_, dt);
  else
    dWorldStep(world_, dt);
  dJointGroupEmpty(contact_group_);
  if (timers_) {
    const auto t2 = Clock::now();
    timers_->collision_seconds += std::chrono::duration<double>(t1 - t0).count();
    timers_->step_seconds += std::chrono::duration<double>(t2 - t1).count();
  }
  outcome.finite = StateIsSane();
  return outcome;
}

std::array<double, 3> HexapodWorld::TorsoPosition() const {
  const dReal* p = dBodyGetPosition(torso_);
  return {p[0], p[1], p[2]};
}

std::array<double, 4> HexapodWorld::TorsoQuaternion() const {
  const dReal* q = dBodyGetQuaternion(torso_);
  return {q[0], q[1], q[2], q[3]};
}

std::array<BodyPose, kTracedBodies> HexapodWorld::BodyPoses() const {
  auto pose = [](dBodyID b) {
    const dReal* p = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);
    return BodyPose{{p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]}};
  };
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  std::array<BodyPose, kTracedBodies> poses;
  poses[0] = pose(torso_);
  for (int leg = 0; leg < control::kLegs; ++leg)
    for (int j = 0; j < kJointsPerLeg; ++j)
      poses[1 + kJointsPerLeg * leg + j] =
          legs_[leg].present ? pose(legs_[leg].bodies[j]) : BodyPose{{nan, nan, nan}, {nan, nan, nan, nan}};
  return poses;
}

}  // namespace evosig::sim
