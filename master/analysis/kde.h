// Bivariate Gaussian kernel density estimate, as scipy.stats.gaussian_kde with its default Scott
// bandwidth: kernel covariance Σ = cov(data) · n^(-2/(d+4)) (d = 2; cov with the n - 1 divisor,
// full matrix), density(x) = 1/(n √det(2πΣ)) Σ_i exp(-½ (x - x_i)ᵀ Σ⁻¹ (x - x_i)).
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <span>
#include <vector>

namespace evosig::analysis {

class GaussianKde2d {
 public:
  // Degenerate data (a single point, all points equal, all on a line: Σ not positive definite)
  // would make scipy fail. Then `fallback_bandwidth` (per-axis kernel standard deviations, e.g. one
  // grid step) is added to Σ's diagonal as variances, so the density is a smooth blob of about that
  // size instead of a crash. Throws std::invalid_argument if `points` is empty or a coordinate is
  // not finite.
  GaussianKde2d(std::span<const Eigen::Vector2d> points, const Eigen::Vector2d& fallback_bandwidth);

  double operator()(const Eigen::Vector2d& at) const;

  const Eigen::Matrix2d& kernel_covariance() const { return covariance_; }
  bool regularised() const { return regularised_; }
  std::size_t size() const { return points_.size(); }

 private:
  std::vector<Eigen::Vector2d> points_;  // whitened: L⁻¹ x_i with Σ = L Lᵀ
  Eigen::Matrix2d covariance_;
  Eigen::Matrix2d whitening_;   // L⁻¹
  double normalisation_ = 0.0;  // 1 / (n √det(2πΣ))
  bool regularised_ = false;
};

struct GridAxis {
  double lo = 0.0;
  double hi = 1.0;
  std::size_t points = 100;
  double At(std::size_t i) const;  // numpy.linspace(lo, hi, points)[i]
};

// density[iy * x.points + ix] at (x.At(ix), y.At(iy)): rows of constant y, y ascending.
std::vector<double> EvaluateOnGrid(const GaussianKde2d& kde, const GridAxis& x, const GridAxis& y);

}  // namespace evosig::analysis
