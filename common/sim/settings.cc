#include "common/sim/settings.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/reflection.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include "common/util/fnv1a.h"

namespace evosig::sim {

v1::SimulationSettings DefaultSimulationSettings() {
  constexpr double pi = std::numbers::pi;
  v1::SimulationSettings s;
  // §1.1 body
  s.set_torso_size_x(0.20);
  s.set_torso_size_y(0.24);
  s.set_torso_size_z(0.04);
  s.set_torso_mass(1.5);
  s.set_coxa_radius(0.02);
  s.set_coxa_length(0.06);
  s.set_coxa_mass(0.0288);
  s.set_femur_radius(0.02);
  s.set_femur_length(0.085);
  s.set_femur_mass(0.141);
  s.set_tibia_radius(0.025);
  s.set_tibia_length(0.145);
  s.set_tibia_mass(0.088);
  s.set_initial_torso_height(0.255);
  s.set_joint_stop(pi / 2);
  // §1.2 servos
  s.set_servo_gain(16.0);
  s.set_servo_max_velocity(6.28);
  s.set_servo_max_torque(1.5);
  s.set_s1_range(pi / 8);
  s.set_s2_range(pi / 4);
  // §1.3 world
  s.set_gravity(-9.81);
  s.set_contact_max_correcting_vel(100.0);
  s.set_stepper(v1::STEPPER_WORLD_STEP);
  s.set_control_step(0.015);
  s.set_quickstep_iterations(20);
  s.set_max_contacts_per_pair(10);
  s.set_friction_mu(0.8);
  s.set_slip(0.01);
  s.set_soft_erp(0.1);
  s.set_soft_cfm(0.001);
  // §1.4 evaluation
  s.set_drop_step(0.001);
  s.set_drop_max_steps(1000);
  s.set_drop_stable_steps(100);
  s.set_drop_stable_tolerance(1e-5);
  s.set_duration(5.0);
  s.set_settle_max_steps(1000);
  s.set_settle_stable_steps(30);
  s.set_settle_stable_tolerance(1e-4);
  s.set_settle_max_drift(0.4);
  // §3.2 CPG
  s.set_cpg_frequency(1.0);
  s.set_cpg_coupling_weight(20.0);
  s.set_cpg_beta(10.0);
  s.set_cpg_timing(v1::CPG_TIMING_ORIGINAL_CODE);
  s.set_cpg_original_dt(0.02);
  // Fidelity to the authors' code (docs/fidelity.md)
  s.set_servo_angle(v1::SERVO_ANGLE_PREVIOUS_STEP);
  s.set_contact_rows(v1::CONTACT_ROWS_BEFORE_STEP);
  s.set_stop_at_death(true);
  s.set_flip_check_steps(25);
  s.set_cpg_reset_order(v1::CPG_RESET_AFTER_INTEGRATION);
  s.set_settle_drift_check(v1::SETTLE_DRIFT_AT_END);
  s.set_controller_warmup_call(true);
  s.set_start_at_rest(true);
  return s;
}

v1::SimulationSettings CompleteSimulationSettings(const v1::SimulationSettings& overrides) {
  v1::SimulationSettings s = DefaultSimulationSettings();
  s.MergeFrom(overrides);  // proto3 `optional`: only present fields are merged
  return s;
}

namespace {

void Require(bool ok, const char* field, const std::string& why) {
  if (!ok) throw InvalidSettings(std::string("simulation setting '") + field + "' " + why);
}

}  // namespace

void ValidateSimulationSettings(const v1::SimulationSettings& s) {
  const auto* descriptor = s.GetDescriptor();
  const auto* reflection = s.GetReflection();
  for (int i = 0; i < descriptor->field_count(); ++i) {
    const auto* field = descriptor->field(i);
    Require(reflection->HasField(s, field), field->name().c_str(), "is missing");
    if (field->cpp_type() == google::protobuf::FieldDescriptor::CPPTYPE_DOUBLE)
      Require(std::isfinite(reflection->GetDouble(s, field)), field->name().c_str(), "is not finite");
  }
  auto positive = [](double v, const char* name) { Require(v > 0, name, "must be > 0"); };
  positive(s.torso_size_x(), "torso_size_x");
  positive(s.torso_size_y(), "torso_size_y");
  positive(s.torso_size_z(), "torso_size_z");
  positive(s.torso_mass(), "torso_mass");
  positive(s.coxa_mass(), "coxa_mass");
  positive(s.femur_mass(), "femur_mass");
  positive(s.tibia_mass(), "tibia_mass");
  positive(s.coxa_radius(), "coxa_radius");
  positive(s.femur_radius(), "femur_radius");
  positive(s.tibia_radius(), "tibia_radius");
  Require(s.coxa_length() > 2 * s.coxa_radius(), "coxa_length", "must exceed twice coxa_radius");
  Require(s.femur_length() > 2 * s.femur_radius(), "femur_length", "must exceed twice femur_radius");
  Require(s.tibia_length() > 2 * s.tibia_radius(), "tibia_length", "must exceed twice tibia_radius");
  positive(s.initial_torso_height(), "initial_torso_height");
  positive(s.joint_stop(), "joint_stop");
  positive(s.servo_gain(), "servo_gain");
  positive(s.servo_max_velocity(), "servo_max_velocity");
  positive(s.servo_max_torque(), "servo_max_torque");
  Require(s.control_step() > 0 && s.control_step() <= 1.0, "control_step", "must be in (0, 1] s");
  Require(s.drop_step() > 0 && s.drop_step() <= 1.0, "drop_step", "must be in (0, 1] s");
  Require(s.duration() > 0 && s.duration() / s.control_step() <= 1e6, "duration",
          "must be > 0 and at most a million control steps");
  Require(s.stepper() == v1::STEPPER_WORLD_STEP || s.stepper() == v1::STEPPER_QUICK_STEP, "stepper",
          "must be STEPPER_WORLD_STEP or STEPPER_QUICK_STEP");
  Require(s.cpg_timing() == v1::CPG_TIMING_SIMULATED || s.cpg_timing() == v1::CPG_TIMING_ORIGINAL_CODE, "cpg_timing",
          "must be CPG_TIMING_SIMULATED or CPG_TIMING_ORIGINAL_CODE");
  Require(s.servo_angle() == v1::SERVO_ANGLE_PREVIOUS_STEP || s.servo_angle() == v1::SERVO_ANGLE_CURRENT, "servo_angle",
          "must be SERVO_ANGLE_PREVIOUS_STEP or SERVO_ANGLE_CURRENT");
  Require(s.contact_rows() == v1::CONTACT_ROWS_BEFORE_STEP || s.contact_rows() == v1::CONTACT_ROWS_AFTER_STEP,
          "contact_rows", "must be CONTACT_ROWS_BEFORE_STEP or CONTACT_ROWS_AFTER_STEP");
  Require(
      s.cpg_reset_order() == v1::CPG_RESET_AFTER_INTEGRATION || s.cpg_reset_order() == v1::CPG_RESET_BEFORE_INTEGRATION,
      "cpg_reset_order", "must be CPG_RESET_AFTER_INTEGRATION or CPG_RESET_BEFORE_INTEGRATION");
  Require(s.settle_drift_check() == v1::SETTLE_DRIFT_AT_END || s.settle_drift_check() == v1::SETTLE_DRIFT_EVERY_STEP,
          "settle_drift_check", "must be SETTLE_DRIFT_AT_END or SETTLE_DRIFT_EVERY_STEP");
  Require(s.flip_check_steps() <= 1000000, "flip_check_steps", "must be at most 1e6");
  Require(s.max_contacts_per_pair() >= 1 && s.max_contacts_per_pair() <= 64, "max_contacts_per_pair",
          "must be in [1, 64]");
  Require(s.quickstep_iterations() >= 1 && s.quickstep_iterations() <= 10000, "quickstep_iterations",
          "must be in [1, 10000]");
  Require(s.friction_mu() >= 0, "friction_mu", "must be >= 0");
  Require(s.drop_max_steps() <= 1000000, "drop_max_steps", "must be at most 1e6");
  Require(s.settle_max_steps() <= 1000000, "settle_max_steps", "must be at most 1e6");
  positive(s.cpg_original_dt(), "cpg_original_dt");
}

std::uint64_t SimulationSettingsHash(const v1::SimulationSettings& s) {
  std::uint64_t h = util::kFnv1aOffset;
  auto mix = [&h](const void* data, std::size_t n) { h = util::Fnv1a(data, n, h); };
  const auto* descriptor = s.GetDescriptor();
  const auto* reflection = s.GetReflection();
  for (int i = 0; i < descriptor->field_count(); ++i) {
    const auto* field = descriptor->field(i);
    const int number = field->number();
    mix(&number, sizeof number);
    if (!reflection->HasField(s, field)) continue;
    switch (field->cpp_type()) {
      case google::protobuf::FieldDescriptor::CPPTYPE_DOUBLE: {
        double v = reflection->GetDouble(s, field);
        mix(&v, sizeof v);
        break;
      }
      case google::protobuf::FieldDescriptor::CPPTYPE_UINT32: {
        std::uint32_t v = reflection->GetUInt32(s, field);
        mix(&v, sizeof v);
        break;
      }
      case google::protobuf::FieldDescriptor::CPPTYPE_BOOL: {
        const std::uint8_t v = reflection->GetBool(s, field) ? 1 : 0;
        mix(&v, sizeof v);
        break;
      }
      case google::protobuf::FieldDescriptor::CPPTYPE_ENUM: {
        int v = reflection->GetEnumValue(s, field);
        mix(&v, sizeof v);
        break;
      }
      default:
        // A field of another type would silently drop out of the hash, and a master and a worker that
        // differ in it would shake hands: make adding one fail at once.
        throw std::logic_error("SimulationSettingsHash: field " + field->name() + " has a type it does not hash");
    }
  }
  return h;
}

int ControlSteps(const v1::SimulationSettings& s) {
  // t_k = k * dt for k = 0, 1, ... while t_k < duration; the epsilon absorbs rounding of duration/dt.
  return static_cast<int>(std::ceil(s.duration() / s.control_step() - 1e-9));
}

}  // namespace evosig::sim
