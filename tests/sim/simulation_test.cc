#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/util/contact_bits.h"
#include "tests/support/sim_fixtures.h"

namespace evosig::sim {
namespace {

using testing::StillGenome;
using testing::TaskFor;
using testing::TripodGenome;

bool Contact(const v1::EvaluationResult& r, int t, int leg) { return util::GetBit(r.contacts(), t * 6 + leg); }

TEST(Simulation, SettledPoseStandsOnSixFeet) {
  const RobotState start = SettleStartState(DefaultSimulationSettings(), {});
  for (int leg = 0; leg < control::kLegs; ++leg) EXPECT_TRUE(start.contacts[leg]) << "leg " << leg;
  const auto& torso = start.bodies[0];
  // Tibia tips hang 0.145 m below the torso centre; they rest on the ground within a few mm.
  EXPECT_NEAR(torso.position[2], 0.145, 0.01);
  EXPECT_NEAR(torso.position[0], 0.0, 1e-3);
  EXPECT_NEAR(torso.position[1], 0.0, 1e-3);
  // Level: the quaternion is close to identity.
  EXPECT_GT(std::abs(torso.quaternion[0]), 0.999);
}

TEST(Simulation, DamagedStartPoseHasNoContactForRemovedLegs) {
  for (std::vector<int> removed : {std::vector<int>{1}, {1, 4}, {1, 3}}) {
    const RobotState start = SettleStartState(DefaultSimulationSettings(), removed);
    EXPECT_EQ(start.bodies.size(), 1 + 3 * (6 - removed.size()));
    for (int leg : removed) EXPECT_FALSE(start.contacts[leg]);
  }
}

TEST(Simulation, HandDesignedTripodWalksForward) {
  StartStateCache cache;
  const auto r = eval::Evaluate(TaskFor(TripodGenome()), cache);
  EXPECT_FALSE(r.dead()) << r.death_detail();
  EXPECT_GT(r.forward_displacement(), 0.4);
  EXPECT_LT(std::abs(r.angle_degrees()), 20.0);
  // A tripod: legs 0 and 1 are mostly in opposite phases of contact.
  int differing = 0;
  for (int t = 50; t < 334; ++t) differing += Contact(r, t, 0) != Contact(r, t, 1);
  EXPECT_GT(differing, 100);
}

TEST(Simulation, ZeroAmplitudeGenomeStaysPut) {
  StartStateCache cache;
  const auto r = eval::Evaluate(TaskFor(StillGenome()), cache);
  EXPECT_FALSE(r.dead());
  EXPECT_LT(std::abs(r.x()), 1e-3);
  EXPECT_LT(std::abs(r.y()), 1e-3);
  // Row 0 holds the flags before the first step, a fresh world's: none (the authors' alignment).
  for (int leg = 0; leg < 6; ++leg) ASSERT_FALSE(Contact(r, 0, leg));
  for (int t = 1; t < 334; ++t)
    for (int leg = 0; leg < 6; ++leg) ASSERT_TRUE(Contact(r, t, leg));
}

TEST(Simulation, ResultFollowsTheSpecDefinitions) {
  StartStateCache cache;
  const auto r = eval::Evaluate(TaskFor(TripodGenome()), cache);
  EXPECT_EQ(r.task_id(), 7u);
  EXPECT_EQ(r.contact_rows(), 334u);
  EXPECT_EQ(r.contact_legs(), 6u);
  EXPECT_EQ(r.contacts().size(), (334u * 6 + 7) / 8);
  EXPECT_EQ(r.forward_displacement(), r.y());
  EXPECT_DOUBLE_EQ(r.angle_degrees(), std::atan2(-r.x(), r.y()) * 180 / std::numbers::pi);
  EXPECT_GE(r.physics_steps(), 334u);
  EXPECT_LE(r.physics_steps(), 334u + 1000u);
}

TEST(Simulation, RemovedLegsNeverTouchTheGround) {
  StartStateCache cache;
  random::Rng rng(21);
  for (std::vector<std::uint32_t> removed : {std::vector<std::uint32_t>{1}, {1, 4}, {1, 3}}) {
    std::vector<v1::Genome> genomes = {TripodGenome()};
    for (auto e : genome::AllEncodings()) genomes.push_back(genome::RandomGenome(e, rng));
    for (const auto& g : genomes) {
      const auto r = eval::Evaluate(TaskFor(g, removed), cache);
      for (auto leg : removed)
        for (int t = 0; t < 334; ++t) ASSERT_FALSE(Contact(r, t, leg)) << "leg " << leg << " t " << t;
    }
  }
}

class CountingTrace : public eval::TraceSink {
 public:
  void OnControlStep(const eval::TraceSample& s) override { samples.push_back(s); }
  std::vector<eval::TraceSample> samples;
};

TEST(Simulation, TraceHasOneSamplePerControlStepMatchingTheContacts) {
  StartStateCache cache;
  CountingTrace trace;
  const auto r = eval::Evaluate(TaskFor(TripodGenome(), {4}), cache, &trace);
  ASSERT_EQ(trace.samples.size(), 334u);
  for (int t = 0; t < 334; ++t) {
    EXPECT_NEAR(trace.samples[t].time, t * 0.015, 1e-12);
    // A sample holds the contacts after its step; the gait matrix records them one row later.
    if (t + 1 < 334)
      for (int leg = 0; leg < 6; ++leg) ASSERT_EQ(trace.samples[t].contacts[leg], Contact(r, t + 1, leg));
    EXPECT_TRUE(std::isnan(trace.samples[t].angles[12]));                  // leg 4, s1: removed
    EXPECT_EQ(trace.samples[t].targets[2], -trace.samples[t].targets[1]);  // s3 = −s2
  }
}

TEST(Simulation, ServosTrackTheirTargetsWithTheLagOfAProportionalServo) {
  StartStateCache cache;
  CountingTrace trace;
  eval::Evaluate(TaskFor(TripodGenome()), cache, &trace);
  // A servo ω = 16·(target − θ) lags a moving target by about (target speed)/16. The lightly
  // loaded hips (s1) stay within that lag; the knees carry the body at 1.5 N·m and may lag more,
  // but on average every joint stays close to its target.
  double worst_hip_excess = 0, mean_error = 0;
  int samples = 0;
  for (std::size_t t = 100; t < trace.samples.size(); ++t)
    for (int j = 0; j < 18; ++j) {
      const double target = trace.samples[t - 1].targets[j];
      const double speed = std::abs(target - trace.samples[t - 2].targets[j]) / 0.015;
      const double error = std::abs(trace.samples[t].angles[j] - target);
      if (j % 3 == 0) worst_hip_excess = std::max(worst_hip_excess, error - speed / 16.0);
      mean_error += error;
      ++samples;
    }
  EXPECT_LT(worst_hip_excess, 0.03);
  EXPECT_LT(mean_error / samples, 0.15);
}

}  // namespace
}  // namespace evosig::sim
