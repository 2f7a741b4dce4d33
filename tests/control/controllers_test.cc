#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/control/ann_controller.h"
#include "common/control/controller.h"
#include "common/control/cpg_controller.h"
#include "common/control/supg_controller.h"
#include "common/genome/encoding.h"
#include "common/genome/random_genome.h"
#include "common/sim/settings.h"

namespace evosig::control {
namespace {

const v1::SimulationSettings& Settings() {
  static const v1::SimulationSettings s = sim::DefaultSimulationSettings();
  return s;
}

FootContacts RandomContacts(random::Rng& rng) {
  FootContacts c{};
  for (auto& f : c) f = rng.Bernoulli(0.5);
  return c;
}

TEST(Controllers, EveryEncodingKeepsTargetsWithinTheServoRanges) {
  random::Rng rng(5);
  const double s1 = Settings().s1_range(), s2 = Settings().s2_range();
  for (auto encoding : genome::AllEncodings()) {
    for (int g = 0; g < 20; ++g) {
      auto controller = Develop(genome::RandomGenome(encoding, rng), Settings());
      controller->Reset();
      JointTargets targets{};
      for (int k = 0; k < 334; ++k) {
        controller->Step(k * 0.015, RandomContacts(rng), targets);
        for (int leg = 0; leg < kLegs; ++leg) {
          ASSERT_TRUE(std::isfinite(targets[leg][0]) && std::isfinite(targets[leg][1]));
          ASSERT_LE(std::abs(targets[leg][0]), s1 + 1e-12) << genome::EncodingName(encoding);
          ASSERT_LE(std::abs(targets[leg][1]), s2 + 1e-12) << genome::EncodingName(encoding);
        }
      }
    }
  }
}

TEST(Controllers, ResetReplaysTheSameTargets) {
  random::Rng rng(6);
  for (auto encoding : genome::AllEncodings()) {
    auto controller = Develop(genome::RandomGenome(encoding, rng), Settings());
    std::vector<double> first, second;
    for (auto* run : {&first, &second}) {
      controller->Reset();
      random::Rng contacts(9);
      JointTargets t{};
      for (int k = 0; k < 100; ++k) {
        controller->Step(k * 0.015, RandomContacts(contacts), t);
        for (auto& leg : t) run->insert(run->end(), leg.begin(), leg.end());
      }
    }
    EXPECT_EQ(first, second) << genome::EncodingName(encoding);
  }
}

TEST(Controllers, DirectGenesMapToAmplitudesAndBiases) {
  v1::Genome g;
  g.set_encoding(v1::ENCODING_DIRECT);
  for (int i = 0; i < 23; ++i) g.add_direct_genes(i < 12 ? 0.5 : 0.25);
  const CpgParameters p = CpgParametersFromGenes(g, Settings());
  EXPECT_DOUBLE_EQ(p.amplitude[2], 0.5 * std::numbers::pi / 8);  // s1 oscillator of leg 0
  EXPECT_DOUBLE_EQ(p.amplitude[3], 0.5 * std::numbers::pi / 4);  // s2 oscillator of leg 0
  EXPECT_DOUBLE_EQ(p.tree_bias[0], 0.25 * 2 * std::numbers::pi);
}

// A CPPN whose outputs are linear(w0 · bias) and linear(w1 · bias): constants.
v1::Genome ConstantCppn(v1::Encoding encoding, double w0, double w1) {
  random::Rng rng(1);
  v1::Genome g = genome::RandomGenome(encoding, rng);
  const int inputs = encoding == v1::ENCODING_SUPG ? 4 : 5;
  for (int o = 0; o < 2; ++o) g.mutable_cppn()->mutable_neurons(inputs + o)->set_activation(v1::ACTIVATION_LINEAR);
  for (auto& c : *g.mutable_cppn()->mutable_connections()) {
    const bool from_bias = c.source() == static_cast<std::uint32_t>(inputs - 1);
    const bool to_first = c.target() == static_cast<std::uint32_t>(inputs);
    c.set_weight(from_bias ? (to_first ? w0 : w1) : 0.0);
  }
  return g;
}

TEST(Controllers, CppnCpgScalesOutputsToTheRanges) {
  // Inputs are scaled by 3, so the bias input is 3 and linear(w·3) = w (for |w·3| ≤ 3).
  const v1::Genome g = ConstantCppn(v1::ENCODING_CPG, 0.5, -0.5);
  const CpgParameters p = CpgParametersFromCppn(Cppn(g.cppn()), Settings());
  EXPECT_NEAR(p.amplitude[2], 0.75 * std::numbers::pi / 8, 1e-15);
  EXPECT_NEAR(p.amplitude[0], 0.75 * std::numbers::pi / 4, 1e-15);
  EXPECT_NEAR(p.tree_bias[5], 0.5 * std::numbers::pi, 1e-15);
}

TEST(Controllers, CpgFeedbackResetsTheHipPhaseOnTouchdownBeforeIntegrating) {
  const v1::Genome g = ConstantCppn(v1::ENCODING_CPG_FB, 0.5, 0.3);
  const CpgParameters p = CpgParametersFromCppn(Cppn(g.cppn()), Settings());
  CpgController feedback(p, PhaseReset::kBeforeIntegration, 0.015), open_loop(p, PhaseReset::kNone, 0.015);
  CpgNetwork expected(p);
  JointTargets a{}, b{};
  FootContacts up{}, down{};
  down[0] = down[4] = true;  // touchdown of legs 0 (right) and 4 (left)
  for (int k = 0; k < 10; ++k) {
    feedback.Step(k * 0.015, up, a);
    open_loop.Step(k * 0.015, up, b);
    expected.Advance(0.015);
    EXPECT_EQ(a, b);  // no touchdown, no difference
  }
  feedback.Step(0.15, down, a);
  expected.SetPhase(kLegOscillators[0][0], std::numbers::pi);
  expected.SetPhase(kLegOscillators[4][0], 0.0);
  expected.Advance(0.015);
  for (int i = 0; i < kOscillators; ++i) EXPECT_DOUBLE_EQ(feedback.network().phase(i), expected.phase(i));
  // Feet already down in the first observation are not touchdowns.
  CpgController fresh(p, PhaseReset::kBeforeIntegration, 0.015);
  CpgNetwork untouched(p);
  fresh.Step(0, down, a);
  untouched.Advance(0.015);
  EXPECT_DOUBLE_EQ(fresh.network().phase(2), untouched.phase(2));
}

TEST(Controllers, CpgFeedbackAsTheAuthorsIntegratesThenSetsTheAnteriorExtremePosition) {
  const v1::Genome g = ConstantCppn(v1::ENCODING_CPG_FB, 0.5, 0.3);
  const CpgParameters p = CpgParametersFromCppn(Cppn(g.cppn()), Settings());
  CpgController feedback(p, PhaseReset::kAfterIntegration, 0.02);
  CpgNetwork expected(p);
  JointTargets targets{};
  FootContacts up{}, down{};
  down[1] = down[3] = true;  // touchdown of legs 1 (right) and 3 (left)
  for (int k = 0; k < 7; ++k) {
    feedback.Step(k * 0.015, up, targets);
    expected.Advance(0.02);
  }
  feedback.Step(7 * 0.015, down, targets);
  expected.Advance(0.02);
  // The touchdown step's hip targets are exactly A·cos(AEP): −α for a right leg (AEP π), +α for a left one (0).
  const int right = kLegOscillators[1][0], left = kLegOscillators[3][0];
  EXPECT_EQ(feedback.network().phase(right), std::numbers::pi);
  EXPECT_EQ(feedback.network().phase(left), 0.0);
  EXPECT_DOUBLE_EQ(targets[1][0], expected.amplitude(right) * std::cos(std::numbers::pi));
  EXPECT_DOUBLE_EQ(targets[3][0], expected.amplitude(left));
  // The other oscillators integrated as usual, and the s2 oscillators are never reset.
  EXPECT_DOUBLE_EQ(feedback.network().phase(kLegOscillators[1][1]), expected.phase(kLegOscillators[1][1]));
  EXPECT_DOUBLE_EQ(targets[0][0], expected.Output(kLegOscillators[0][0]));
}

TEST(Controllers, SupgWaitsForItsOffsetThenFollowsTheTimer) {
  // SUPG inputs are not scaled: bias = 1, so linear(w · 1) = w/3.
  const v1::Genome g = ConstantCppn(v1::ENCODING_SUPG, 1.5, -1.2);  // o0 = 0.5, o1 = -0.4
  SupgController supg(Cppn(g.cppn()), Settings());
  for (int leg = 0; leg < kLegs; ++leg) EXPECT_NEAR(supg.offset(leg), 0.3, 1e-15);  // (−0.4 + 1)/2
  JointTargets t{};
  FootContacts none{};
  supg.Step(0.0, none, t);
  EXPECT_EQ(t[0][0], 0.0);
  supg.Step(0.29, none, t);  // t ≤ offset: still zero
  EXPECT_EQ(t[3][1], 0.0);
  supg.Step(0.315, none, t);
  EXPECT_NEAR(t[0][0], 0.5 * std::numbers::pi / 8, 1e-15);
  EXPECT_NEAR(t[0][1], 0.5 * std::numbers::pi / 4, 1e-15);
  EXPECT_NEAR(supg.timer(0), 0.015, 1e-15);
}

TEST(Controllers, SupgTimerRestartsOnTouchdownAndSaturatesAtOne) {
  const v1::Genome g = ConstantCppn(v1::ENCODING_SUPG, 1.5, -3.0);  // offset 0
  SupgController supg(Cppn(g.cppn()), Settings());
  JointTargets t{};
  FootContacts none{}, leg2{};
  leg2[2] = true;
  double time = 0.015;
  for (int k = 0; k < 100; ++k, time += 0.015) supg.Step(time, none, t);
  // Each query first clamps the timer to 1, then it advances by one control step.
  EXPECT_NEAR(supg.timer(2), 1.015, 1e-9);
  supg.Step(time + 0.015, leg2, t);  // touchdown of leg 2 only
  EXPECT_NEAR(supg.timer(2), 0.015, 1e-12);
  EXPECT_NEAR(supg.timer(1), 1.015, 1e-9);
}

TEST(Controllers, AnnAveragesFourSubSamplesAndFeedsBackItsOutputs) {
  random::Rng rng(8);
  const v1::Genome g = genome::RandomGenome(v1::ENCODING_ANN, rng);
  AnnController ann(Cppn(g.cppn()), Settings());
  Eigen::Matrix<double, kAnnOutputs, 1> previous = Eigen::Matrix<double, kAnnOutputs, 1>::Zero();
  JointTargets t{};
  FootContacts none{};
  for (int k = 0; k < 3; ++k) {
    const double time = k * 0.015;
    Eigen::Matrix<double, kAnnOutputs, 1> sum = Eigen::Matrix<double, kAnnOutputs, 1>::Zero();
    for (int s = 0; s < 4; ++s) {
      Eigen::Matrix<double, kAnnInputs, 1> in;
      in.head<kAnnOutputs>() = previous;
      in(12) = std::sin(2 * std::numbers::pi * (time + s * 0.00375));
      in(13) = std::cos(2 * std::numbers::pi * (time + s * 0.00375));
      previous = ann.Propagate(in);
      sum += previous;
    }
    ann.Step(time, none, t);
    for (int leg = 0; leg < kLegs; ++leg) {
      EXPECT_DOUBLE_EQ(t[leg][0], sum(2 * leg) / 4 * std::numbers::pi / 8);
      EXPECT_DOUBLE_EQ(t[leg][1], sum(2 * leg + 1) / 4 * std::numbers::pi / 4);
    }
  }
}

TEST(Controllers, AnnNeuronIsTanhOfFiveTimesThePotentialPlusBias) {
  random::Rng rng(12);
  const v1::Genome g = genome::RandomGenome(v1::ENCODING_ANN, rng);
  AnnController ann(Cppn(g.cppn()), Settings());
  const AnnWeights& w = ann.weights();
  Eigen::Matrix<double, kAnnInputs, 1> in = Eigen::Matrix<double, kAnnInputs, 1>::Constant(0.3);
  Eigen::Matrix<double, kAnnHidden, 1> hidden;
  for (int h = 0; h < kAnnHidden; ++h) hidden(h) = std::tanh(5 * w.input_to_hidden.row(h).dot(in) + w.hidden_bias(h));
  const auto out = ann.Propagate(in);
  for (int o = 0; o < kAnnOutputs; ++o)
    EXPECT_NEAR(out(o), std::tanh(5 * w.hidden_to_output.row(o).dot(hidden) + w.output_bias(o)), 1e-14);
  for (int h = 0; h < kAnnHidden; ++h)
    for (int i = 0; i < kAnnInputs; ++i) ASSERT_LE(std::abs(w.input_to_hidden(h, i)), 2.0);
}

}  // namespace
}  // namespace evosig::control
