// A tiny encoding that lives in the tests only, to show that a new encoding is one controller plus
// one RegisterEncoding call (docs/architecture.md): "static-pose" queries a CPPN once per servo at
// (x, y, bias) and holds that pose. Validation, random genomes, mutation and evaluation take it as
// they take the five.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "common/control/controller.h"
#include "common/control/cppn.h"
#include "common/eval/evaluate.h"
#include "common/genome/random_genome.h"
#include "common/genome/validate.h"
#include "common/sim/settings.h"
#include "master/hexapod/cppn_mutation.h"

namespace evosig {
namespace {

// An encoding number no built-in uses (proto3 enums carry unknown values).
constexpr auto kStaticPose = static_cast<v1::Encoding>(100);
constexpr std::array<v1::Activation, 2> kStaticPoseFunctions = {v1::ACTIVATION_SINE, v1::ACTIVATION_LINEAR};

// --- the controller file of the new encoding ---------------------------------------------------
class StaticPoseController : public Controller {
 public:
  StaticPoseController(const Cppn& cppn, const v1::SimulationSettings& s) {
    for (int leg = 0; leg < kLegs; ++leg)
      for (int joint = 0; joint < 2; ++joint) {
        const Point2 p = kServoPositions[leg][joint];
        const double in[3] = {p.x, p.y, 1.0};
        double out[1];
        cppn.Query(in, out);
        pose_[leg][joint] = std::clamp(out[0], -1.0, 1.0) * (joint == 0 ? s.s1_range() : s.s2_range());
      }
  }
  void Reset() override {}
  void Step(double, const FootContacts&, JointTargets& targets) override { targets = pose_; }

 private:
  JointTargets pose_{};
};

std::unique_ptr<Controller> DevelopStaticPose(const v1::Genome& genome, const v1::SimulationSettings& s) {
  return std::make_unique<StaticPoseController>(Cppn(genome.cppn()), s);
}

// --- the one registration line -------------------------------------------------------------------
const bool kRegistered =
    (RegisterEncoding({kStaticPose, "static-pose", true, 3, 1, kStaticPoseFunctions}, &DevelopStaticPose), true);

TEST(RegisteredEncoding, IsKnownByNameAndTraits) {
  ASSERT_TRUE(kRegistered);
  EXPECT_EQ(EncodingFromName("static-pose"), kStaticPose);
  EXPECT_EQ(EncodingName(kStaticPose), "static-pose");
  EXPECT_EQ(TraitsOf(kStaticPose).cppn_inputs, 3);
  EXPECT_EQ(AllEncodings().size(), 5u);  // the paper's five stay the presets' encodings
  EXPECT_THROW(RegisterEncoding({kStaticPose, "another", true, 3, 1, kStaticPoseFunctions}, &DevelopStaticPose),
               std::invalid_argument);
  EXPECT_THROW(
      RegisterEncoding({static_cast<v1::Encoding>(101), "supg", true, 3, 1, kStaticPoseFunctions}, &DevelopStaticPose),
      std::invalid_argument);
}

TEST(RegisteredEncoding, RandomGenomesValidateAndMutationsStayInItsFunctions) {
  Rng rng(3);
  v1::Genome genome = RandomGenome(kStaticPose, rng);
  EXPECT_NO_THROW(ValidateGenome(genome));
  int inputs = 0, outputs = 0;
  for (const auto& n : genome.cppn().neurons()) {
    inputs += n.role() == v1::NEURON_ROLE_INPUT;
    outputs += n.role() == v1::NEURON_ROLE_OUTPUT;
  }
  EXPECT_EQ(inputs, 3);
  EXPECT_EQ(outputs, 1);
  for (int i = 0; i < 300; ++i) {
    hexapod::MutateCppn(genome, hexapod::CppnMutationSettings{}, 4.0, rng);
    ASSERT_NO_THROW(ValidateGenome(genome));
    for (const auto& n : genome.cppn().neurons())
      if (n.role() != v1::NEURON_ROLE_INPUT)
        ASSERT_TRUE(n.activation() == v1::ACTIVATION_SINE || n.activation() == v1::ACTIVATION_LINEAR);
  }
}

TEST(RegisteredEncoding, EvaluatesAndHoldsItsPose) {
  Rng rng(4);
  v1::EvaluationTask task;
  *task.mutable_genome() = RandomGenome(kStaticPose, rng);
  *task.mutable_settings() = DefaultSimulationSettings();
  task.set_record_joint_targets(true);
  StartStateCache cache;
  const auto r = Evaluate(task, cache);
  ASSERT_EQ(r.joint_targets_size(), 335 * 18);
  StaticPoseController expected(Cppn(task.genome().cppn()), task.settings());
  JointTargets pose{};
  expected.Step(0, {}, pose);
  for (int call = 0; call < 335; ++call)
    for (int leg = 0; leg < kLegs; ++leg) {
      ASSERT_EQ(r.joint_targets(call * 18 + 3 * leg), pose[leg][0]);
      ASSERT_EQ(r.joint_targets(call * 18 + 3 * leg + 1), pose[leg][1]);
    }
  // A held pose barely moves the robot.
  EXPECT_LT(std::hypot(r.x(), r.y()), 0.05);
}

}  // namespace
}  // namespace evosig
