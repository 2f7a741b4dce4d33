#include "common/util/shortest_number.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "common/random/rng.h"

namespace evosig::util {
namespace {

TEST(ShortestNumber, WritesWhatAPersonExpects) {
  EXPECT_EQ(ShortestNumber(0.39), "0.39");
  EXPECT_EQ(ShortestNumber(0.1 + 0.2), "0.30000000000000004");  // not 0.3: that is another double
  EXPECT_EQ(ShortestNumber(-10000), "-10000");
  EXPECT_EQ(ShortestNumber(0.0), "0");
  EXPECT_EQ(ShortestNumber(1e-300), "1e-300");
}

TEST(ShortestNumber, ReadsBackExactly) {
  random::Rng rng(5);
  for (int i = 0; i < 100000; ++i) {
    const double v = (rng.Uniform01() - 0.5) * std::pow(10.0, rng.Uniform(-20.0, 20.0));
    const std::string text = ShortestNumber(v);
    ASSERT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
  }
  EXPECT_EQ(std::strtod(ShortestNumber(std::numeric_limits<double>::max()).c_str(), nullptr),
            std::numeric_limits<double>::max());
}

}  // namespace
}  // namespace evosig::util
