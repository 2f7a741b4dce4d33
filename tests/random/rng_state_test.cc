#include <gtest/gtest.h>

#include "common/random/rng.h"

namespace evosig::random {
namespace {

TEST(RngState, RestoredStreamContinuesIdentically) {
  Rng rng(123);
  for (int i = 0; i < 1000; ++i) rng.NextU64();
  const Rng::State saved = rng.state();
  std::vector<double> original;
  for (int i = 0; i < 1000; ++i) {
    original.push_back(rng.Uniform01());
    original.push_back(rng.Normal());
    original.push_back(static_cast<double>(rng.Below(17)));
  }
  Rng restored = Rng::FromState(saved);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(restored.Uniform01(), original[3 * i]);
    ASSERT_EQ(restored.Normal(), original[3 * i + 1]);
    ASSERT_EQ(static_cast<double>(restored.Below(17)), original[3 * i + 2]);
  }
  EXPECT_EQ(restored.state(), rng.state());
}

}  // namespace
}  // namespace evosig::random
