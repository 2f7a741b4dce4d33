#include "master/analysis/descriptive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace evosig::analysis {
namespace {

TEST(Quantile, MatchesNumpyLinear) {
  const std::vector<double> v = {3, 1, 4, 1, 5, 9, 2, 6};
  // [numpy.quantile(v, q) for q in (0.25, 0.5, 0.75, 0.1, 0.9)] (numpy 1.24.2)
  //   -> 1.75, 3.5, 5.25, 1.0, 6.8999999999999995 (the last one bit for bit: numpy's _lerp)
  EXPECT_EQ(Quantile(v, 0.25), 1.75);
  EXPECT_EQ(Quantile(v, 0.5), 3.5);
  EXPECT_EQ(Quantile(v, 0.75), 5.25);
  EXPECT_EQ(Quantile(v, 0.1), 1.0);
  EXPECT_EQ(Quantile(v, 0.9), 6.8999999999999995);
  EXPECT_EQ(Quantile(v, 0.0), 1.0);
  EXPECT_EQ(Quantile(v, 1.0), 9.0);
}

TEST(Summarize, MedianQuartilesIqr) {
  const std::vector<double> v = {10, 20, 30, 40, 50};
  const Summary s = Summarize(v);
  EXPECT_EQ(s.n, 5u);
  EXPECT_EQ(s.median, 30.0);
  EXPECT_EQ(s.q1, 20.0);
  EXPECT_EQ(s.q3, 40.0);
  EXPECT_EQ(s.iqr, 20.0);
  EXPECT_EQ(Median(std::vector<double>{7.0}), 7.0);
  const Summary empty = Summarize({});
  EXPECT_EQ(empty.n, 0u);
  EXPECT_TRUE(std::isnan(empty.median));
}

}  // namespace
}  // namespace evosig::analysis
