#include "master/moea/hypervolume.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/random/rng.h"

namespace evosig::moea {
namespace {

using Points = std::vector<std::vector<double>>;

double Hv(const Points& points, const std::vector<double>& ref) { return Hypervolume(points, ref); }

// Inclusion-exclusion over all subsets: exact and independent of the slicing code.
double InclusionExclusion(const Points& points, const std::vector<double>& ref) {
  const std::size_t n = points.size(), d = ref.size();
  double total = 0.0;
  for (std::size_t mask = 1; mask < (std::size_t{1} << n); ++mask) {
    std::vector<double> corner(d, -1e300);
    int members = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (mask >> i & 1) {
        ++members;
        for (std::size_t k = 0; k < d; ++k) corner[k] = std::max(corner[k], points[i][k]);
      }
    double volume = 1.0;
    for (std::size_t k = 0; k < d; ++k) volume *= std::max(0.0, ref[k] - corner[k]);
    total += (members % 2 ? 1.0 : -1.0) * volume;
  }
  return total;
}

TEST(Hypervolume, TwoObjectivesByHand) {
  EXPECT_DOUBLE_EQ(Hv({{0.5, 0.5}}, {1, 1}), 0.25);
  EXPECT_DOUBLE_EQ(Hv({{0, 1}, {1, 0}}, {2, 2}), 3.0);
  // Dominated points, duplicates and points outside the reference box change nothing.
  EXPECT_DOUBLE_EQ(Hv({{0, 1}, {1, 0}, {1.5, 1.5}, {0, 1}, {3, 0}, {0, 2}}, {2, 2}), 3.0);
  EXPECT_DOUBLE_EQ(Hv({}, {1, 1}), 0.0);
}

TEST(Hypervolume, ThreeObjectivesByHand) {
  EXPECT_DOUBLE_EQ(Hv({{0, 0, 0}}, {1, 2, 3}), 6.0);
  EXPECT_DOUBLE_EQ(Hv({{0, 0, 1}, {1, 1, 0}}, {2, 2, 2}), 5.0);
  EXPECT_DOUBLE_EQ(Hv({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {2, 2, 2}), 7.0);
}

TEST(Hypervolume, MatchesInclusionExclusionOnRandomSets) {
  random::Rng rng(42);
  for (std::size_t d : {2u, 3u, 4u})
    for (int trial = 0; trial < 40; ++trial) {
      Points points(1 + rng.Below(9));
      for (auto& p : points) {
        p.resize(d);
        for (double& v : p) v = std::round(rng.Uniform01() * 8.0) / 8.0;  // many ties
      }
      const std::vector<double> ref(d, 1.1);
      ASSERT_NEAR(Hv(points, ref), InclusionExclusion(points, ref), 1e-12) << "d=" << d;
    }
}

TEST(Hypervolume, DenseZdt1FrontApproachesTheAnalyticOptimum) {
  // Front f2 = 1 - sqrt(f1): HV(1.1, 1.1) = integral_0^1 (0.1 + sqrt f1) df1 + 0.1 * 1.1
  //                                        = 0.1 + 2/3 + 0.11.
  const double optimum = 0.1 + 2.0 / 3.0 + 0.11;
  Points front;
  for (int i = 0; i <= 20000; ++i) {
    const double f1 = i / 20000.0;
    front.push_back({f1, 1.0 - std::sqrt(f1)});
  }
  const double hv = Hv(front, {1.1, 1.1});
  EXPECT_LT(hv, optimum);
  EXPECT_NEAR(hv, optimum, 1e-4);
}

}  // namespace
}  // namespace evosig::moea
