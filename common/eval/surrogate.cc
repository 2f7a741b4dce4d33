#include "common/eval/surrogate.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>
#include <vector>

#include "common/genome/validate.h"
#include "common/random/rng.h"
#include "common/sim/settings.h"
#include "common/util/contact_bits.h"
#include "common/util/fnv1a.h"

namespace evosig::eval {
namespace {

// Shape of the made-up outcomes; none of these is a fact about hexapods.
constexpr double kDeathProbability = 0.01;               // rare deaths, as the physics has
constexpr double kMinForward = -0.4, kMaxForward = 1.6;  // m, intact robot
constexpr double kSidewaysSigma = 0.3;                   // m
constexpr double kLossPerRemovedLeg = 0.15;              // share of displacement a removed leg costs
constexpr double kContactNoise = 0.02;                   // share of contact cells flipped

// The key of an individual: its genome's deterministic bytes, then its removed legs sorted. Never
// the task's seed, so an identical task (exact reuse, a replay) always gets the identical outcome.
std::uint64_t IndividualKey(const v1::EvaluationTask& task) {
  std::string bytes;
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    google::protobuf::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    task.genome().SerializeToCodedStream(&coded);
  }
  std::vector<std::uint32_t> legs(task.removed_legs().begin(), task.removed_legs().end());
  std::sort(legs.begin(), legs.end());
  std::uint64_t h = util::Fnv1a(bytes);
  for (std::uint32_t leg : legs) h = util::Fnv1a(&leg, sizeof leg, h ^ 0x9e3779b97f4a7c15ULL);
  return h;
}

struct LegGait {
  double period, duty, phase;  // control steps, share of the period on the ground, control steps
};

struct ServoWave {
  double amplitude, phase;
};

}  // namespace

std::uint64_t EvaluatorSettingsHash(bool surrogate) {
  const std::uint64_t physics = sim::SimulationSettingsHash(sim::DefaultSimulationSettings());
  return surrogate ? util::Fnv1a(std::string_view("evosig surrogate evaluation v1"), physics) : physics;
}

v1::EvaluationResult SurrogateEvaluate(const v1::EvaluationTask& task, TraceSink* trace) {
  ValidateTask(task);
  genome::ValidateGenome(task.genome());
  const auto& s = task.settings();
  random::Rng rng(IndividualKey(task));

  v1::EvaluationResult result;
  result.set_task_id(task.task_id());
  result.set_seed(task.seed());
  const int rows = sim::ControlSteps(s);
  result.set_contact_rows(static_cast<std::uint32_t>(rows));
  result.set_contact_legs(control::kLegs);

  std::array<bool, control::kLegs> removed{};
  for (std::uint32_t leg : task.removed_legs()) removed[leg] = true;
  const double scale = std::max(0.0, 1.0 - kLossPerRemovedLeg * task.removed_legs_size());
  const double y = scale * rng.Uniform(kMinForward, kMaxForward);
  const double x = scale * kSidewaysSigma * rng.Normal();
  const bool dead = rng.Bernoulli(kDeathProbability);
  // A death during the run ends it there when the settings stop at death, as the physics does.
  const int recorded = dead && s.stop_at_death() ? static_cast<int>(rng.Below(static_cast<std::uint64_t>(rows))) : rows;
  if (dead) {
    result.set_dead(true);
    result.set_death_reason(v1::DEATH_REASON_TORSO_CONTACT);
    result.set_death_detail("surrogate: a made-up death (no physics was simulated)");
  }
  const double end = recorded / static_cast<double>(rows);  // where on its line the torso stops
  result.set_x(x * end);
  result.set_y(y * end);

  std::array<LegGait, control::kLegs> gaits;
  for (auto& g : gaits) g = {rng.Uniform(20, 60), rng.Uniform(0.3, 0.8), 0};
  for (auto& g : gaits) g.phase = rng.Uniform(0, g.period);
  std::string packed(util::PackedBytes(static_cast<std::size_t>(rows) * control::kLegs), '\0');
  auto on_ground = [&](int k, int leg) {
    const LegGait& g = gaits[leg];
    return std::fmod(k + g.phase, g.period) < g.duty * g.period;
  };
  for (int k = 0; k < recorded; ++k)
    for (int leg = 0; leg < control::kLegs; ++leg)
      if (!removed[leg] && (on_ground(k, leg) != rng.Bernoulli(kContactNoise)))
        util::SetBit(packed, static_cast<std::size_t>(k) * control::kLegs + leg);
  result.set_contacts(std::move(packed));
  result.set_contact_rows_recorded(static_cast<std::uint32_t>(recorded));
  result.set_physics_steps(static_cast<std::uint32_t>(recorded));  // one made-up step per control step

  const double frequency = rng.Uniform(0.5, 2.0);  // Hz, of every servo's target
  std::array<ServoWave, 18> waves;
  for (auto& w : waves) w = {rng.Uniform(0.1, 0.8), rng.Uniform(0, 2 * std::numbers::pi)};
  const double dt = s.control_step();
  auto target = [&](double t, int servo) {
    return waves[servo].amplitude * std::sin(2 * std::numbers::pi * frequency * t + waves[servo].phase);
  };
  if (task.record_joint_targets()) {
    const int calls = recorded + (s.controller_warmup_call() ? 1 : 0);
    for (int c = 0; c < calls; ++c) {
      const double t = (c - (s.controller_warmup_call() ? 1 : 0)) * dt;
      for (int servo = 0; servo < 18; ++servo) result.add_joint_targets(target(std::max(t, 0.0), servo));
    }
  }
  if (trace) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int k = 0; k < recorded; ++k) {
      TraceSample sample;
      sample.time = k * dt;
      for (int servo = 0; servo < 18; ++servo) {
        sample.targets[servo] = target(sample.time, servo);
        sample.angles[servo] = removed[servo / 3] ? nan : sample.targets[servo];
      }
      const double along = (k + 1) / static_cast<double>(rows);
      sample.torso_position = {x * along, y * along, s.initial_torso_height()};
      sample.torso_quaternion = {1, 0, 0, 0};
      sample.bodies.fill(sim::BodyPose{{nan, nan, nan}, {nan, nan, nan, nan}});
      sample.bodies[0] = {sample.torso_position, sample.torso_quaternion};
      for (int leg = 0; leg < control::kLegs; ++leg) sample.contacts[leg] = !removed[leg] && on_ground(k, leg);
      trace->OnControlStep(sample);
    }
  }
  result.set_forward_displacement(result.y());
  result.set_angle_degrees(std::atan2(-result.x(), result.y()) * 180.0 / std::numbers::pi);
  return result;
}

}  // namespace evosig::eval
