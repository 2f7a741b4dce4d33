#include "master/analysis/kde.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace evosig::analysis {
namespace {

const std::vector<Eigen::Vector2d> kPoints = {{0.1, -0.2}, {0.3, 0.1},  {0.35, -0.5}, {0.8, 0.05},
                                              {0.9, -1.2}, {0.5, -0.3}, {0.62, 0.2}};
const Eigen::Vector2d kGridStep(0.01, 0.03);

// The textbook formula, written out without whitening or Cholesky.
double NaiveDensity(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& at) {
  const double n = static_cast<double>(points.size());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= n;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  cov /= (n - 1);
  cov *= std::pow(n, -2.0 / 6.0);
  const Eigen::Matrix2d inverse = cov.inverse();
  double sum = 0;
  for (const auto& p : points) {
    const Eigen::Vector2d d = at - p;
    sum += std::exp(-0.5 * d.dot(inverse * d));
  }
  return sum / (n * 2 * std::numbers::pi * std::sqrt(cov.determinant()));
}

TEST(GaussianKde2d, MatchesScipyGaussianKde) {
  // pts = numpy.array(kPoints).T; k = scipy.stats.gaussian_kde(pts)
  // k(numpy.array([[0.4,-0.2],[0.0,-2.0],[0.9,-1.0],[0.55,0.0]]).T) ->
  //   [0.8968413912893007, 1.1263767942783303e-07, 0.3122869876413877, 0.7831516807931617]
  // k.covariance -> [[0.04236082, -0.02504882], [-0.02504882, 0.1205455]]
  const GaussianKde2d kde(kPoints, kGridStep);
  EXPECT_FALSE(kde.regularised());
  EXPECT_NEAR(kde({0.4, -0.2}), 0.8968413912893007, 1e-13);
  EXPECT_NEAR(kde({0.0, -2.0}) / 1.1263767942783303e-07, 1.0, 1e-10);
  EXPECT_NEAR(kde({0.9, -1.0}), 0.3122869876413877, 1e-13);
  EXPECT_NEAR(kde({0.55, 0.0}), 0.7831516807931617, 1e-13);
  EXPECT_NEAR(kde.kernel_covariance()(0, 1), -0.02504882, 1e-8);
  EXPECT_NEAR(kde.kernel_covariance()(1, 1), 0.1205455, 1e-7);
}

TEST(GaussianKde2d, GridMatchesNaiveSum) {
  const GaussianKde2d kde(kPoints, kGridStep);
  const GridAxis x{0.0, 1.0, 100}, y{-2.0, 1.0, 100};
  const std::vector<double> grid = EvaluateOnGrid(kde, x, y);
  ASSERT_EQ(grid.size(), 10000u);
  EXPECT_EQ(x.At(99), 1.0);
  EXPECT_EQ(y.At(0), -2.0);
  double integral = 0;
  for (std::size_t iy = 0; iy < 100; iy += 7)
    for (std::size_t ix = 0; ix < 100; ix += 3) {
      const double naive = NaiveDensity(kPoints, {x.At(ix), y.At(iy)});
      EXPECT_NEAR(grid[iy * 100 + ix], naive, 1e-12 * (1 + naive));
    }
  for (double d : grid) integral += d * (1.0 / 99) * (3.0 / 99);
  // Most of the mass lies inside the window (points near its middle, bandwidth ~0.2–0.35).
  EXPECT_GT(integral, 0.7);
  EXPECT_LT(integral, 1.0);
}

TEST(GaussianKde2d, DegenerateDataFallsBackToGridStepKernel) {
  const std::vector<Eigen::Vector2d> same(50, Eigen::Vector2d(0.0, -2.0));  // all lethal, f2 = 0
  const GaussianKde2d kde(same, kGridStep);
  EXPECT_TRUE(kde.regularised());
  EXPECT_NEAR(kde.kernel_covariance()(0, 0), 1e-4, 1e-18);
  // A single Gaussian with σ = (0.01, 0.03) at the point.
  EXPECT_NEAR(kde({0.0, -2.0}), 1.0 / (2 * std::numbers::pi * 0.01 * 0.03), 1e-6);
  EXPECT_TRUE(std::isfinite(kde({0.5, 0.0})));

  // Collinear data (f2 identical, f1 varies): singular covariance, fallback, finite everywhere.
  std::vector<Eigen::Vector2d> line;
  for (int i = 0; i < 30; ++i) line.emplace_back(0.0, -1.0 + 0.05 * i);
  const GaussianKde2d kde_line(line, kGridStep);
  EXPECT_TRUE(kde_line.regularised());
  EXPECT_GT(kde_line({0.0, -0.5}), kde_line({0.05, -0.5}));

  const GaussianKde2d single(std::vector<Eigen::Vector2d>{{0.3, 0.2}}, kGridStep);
  EXPECT_TRUE(single.regularised());
  EXPECT_GT(single({0.3, 0.2}), 0.0);
}

TEST(GaussianKde2d, RejectsEmptyOrNonFiniteData) {
  EXPECT_THROW(GaussianKde2d(std::vector<Eigen::Vector2d>{}, kGridStep), std::invalid_argument);
  EXPECT_THROW(GaussianKde2d(std::vector<Eigen::Vector2d>{{0.1, NAN}, {0.2, 0.3}}, kGridStep), std::invalid_argument);
}

}  // namespace
}  // namespace evosig::analysis
