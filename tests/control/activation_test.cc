#include "common/control/activation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace evosig::control {
namespace {

TEST(Activation, MatchesTheSpecFormulas) {
  for (double p : {-5.0, -1.3, -0.2, 0.0, 0.4, 1.0, 2.7, 6.0}) {
    EXPECT_DOUBLE_EQ(Activate(v1::ACTIVATION_SINE, p), std::sin(p));
    EXPECT_DOUBLE_EQ(Activate(v1::ACTIVATION_SIGMOID, p), 2.0 * (1.0 / (1.0 + std::exp(-p)) - 0.5));
    EXPECT_DOUBLE_EQ(Activate(v1::ACTIVATION_GAUSSIAN, p), std::exp(-p * p));
    EXPECT_DOUBLE_EQ(Activate(v1::ACTIVATION_TANH_SINE, p), std::tanh(4.0 * std::sin(p)));
  }
}

TEST(Activation, LinearClipsAtThree) {
  EXPECT_DOUBLE_EQ(Activate(v1::ACTIVATION_LINEAR, 1.5), 0.5);
  EXPECT_DOUBLE_EQ(Activate(v1::ACTIVATION_LINEAR, 7.0), 1.0);
  EXPECT_DOUBLE_EQ(Activate(v1::ACTIVATION_LINEAR, -9.0), -1.0);
}

TEST(Activation, SigmoidIsCentredAndBounded) {
  EXPECT_DOUBLE_EQ(Activate(v1::ACTIVATION_SIGMOID, 0.0), 0.0);
  EXPECT_NEAR(Activate(v1::ACTIVATION_SIGMOID, 40.0), 1.0, 1e-12);
  EXPECT_NEAR(Activate(v1::ACTIVATION_SIGMOID, -40.0), -1.0, 1e-12);
}

}  // namespace
}  // namespace evosig::control
