#include "master/analysis/kde.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace evosig::analysis {
namespace {

Eigen::Matrix2d SampleCovariance(std::span<const Eigen::Vector2d> points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector2d d = p - mean;
    cov += d * d.transpose();
  }
  if (points.size() > 1) cov /= static_cast<double>(points.size() - 1);
  return cov;
}

// Positive definite with a margin: a covariance whose smaller eigenvalue is ~rounding noise of the
// larger one (collinear data) is as singular as an exactly singular one.
bool WellConditioned(const Eigen::Matrix2d& cov) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(cov, Eigen::EigenvaluesOnly);
  const Eigen::Vector2d values = eigen.eigenvalues();  // ascending
  return values(1) > 0.0 && values(0) > 1e-12 * values(1);
}

}  // namespace

GaussianKde2d::GaussianKde2d(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& fallback_bandwidth) {
  if (points.empty()) throw std::invalid_argument("GaussianKde2d: no points");
  for (const auto& p : points)
    if (!p.allFinite()) throw std::invalid_argument("GaussianKde2d: non-finite point");
  const double n = static_cast<double>(points.size());
  const double scott_factor = std::pow(n, -1.0 / 6.0);  // n^(-1/(d+4)), d = 2
  covariance_ = SampleCovariance(points) * (scott_factor * scott_factor);
  if (!WellConditioned(covariance_)) {
    regularised_ = true;
    covariance_.diagonal() += fallback_bandwidth.cwiseProduct(fallback_bandwidth);
  }
  const Eigen::LLT<Eigen::Matrix2d> cholesky(covariance_);
  if (cholesky.info() != Eigen::Success)
    throw std::invalid_argument("GaussianKde2d: kernel covariance not positive definite");
  const Eigen::Matrix2d lower = cholesky.matrixL();
  whitening_ = lower.inverse();
  const double det = covariance_.determinant();
  normalisation_ = 1.0 / (n * 2.0 * std::numbers::pi * std::sqrt(det));
  points_.reserve(points.size());
  for (const auto& p : points) points_.push_back(whitening_ * p);
}

double GaussianKde2d::operator()(const Eigen::Vector2d& at) const {
  const Eigen::Vector2d w = whitening_ * at;
  double sum = 0.0;
  for (const auto& p : points_) sum += std::exp(-0.5 * (w - p).squaredNorm());
  return sum * normalisation_;
}

double GridAxis::At(std::size_t i) const {
  if (points < 2) return lo;
  if (i + 1 == points) return hi;  // linspace sets the end point exactly
  return lo + static_cast<double>(i) * ((hi - lo) / static_cast<double>(points - 1));
}

std::vector<double> EvaluateOnGrid(const GaussianKde2d& kde, const GridAxis& x, const GridAxis& y) {
  std::vector<double> density;
  density.reserve(x.points * y.points);
  for (std::size_t iy = 0; iy < y.points; ++iy)
    for (std::size_t ix = 0; ix < x.points; ++ix) density.push_back(kde(Eigen::Vector2d(x.At(ix), y.At(iy))));
  return density;
}

}  // namespace evosig::analysis
