// Robust-statistics helpers shared by the estimators: median/MAD scale, Huber weights, and the
// floor that keeps a reported covariance from falling below its Cramér–Rao bound.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

namespace radreg {

/// Median of v (reorders v). 0 for an empty vector.
double median_inplace(std::vector<double>& v);

/// Robust standard deviation of a sample: 1.4826 × median |x − median x| (consistent for a
/// normal distribution). `scratch` is reused to avoid allocations. 0 for an empty sample.
double mad_sigma(std::span<const double> x, std::vector<double>& scratch);

/// Huber IRLS weight ψ(u)/u for a normalised residual u: 1 inside ±k, k/|u| outside.
inline double huber_weight(double u, double k) {
  return k / std::max(std::abs(u), k);  // branchless: the sign of u is unpredictable
}

/// Huber loss ρ(u): u²/2 inside ±k, k(|u| − k/2) outside.
inline double huber_loss(double u, double k) {
  const double a = u < 0.0 ? -u : u;
  return a <= k ? 0.5 * a * a : k * (a - 0.5 * k);
}

/// The smallest covariance C' ⪰ cov with C' ⪰ bound (in the Loewner order along the bound's
/// whitened eigen-directions): in coordinates where `bound` is the identity, the eigenvalues of
/// `cov` are raised to at least 1. Returns `cov` unchanged if `bound` is not positive definite.
Eigen::MatrixXd floor_to_bound(const Eigen::MatrixXd& cov, const Eigen::MatrixXd& bound);

}  // namespace radreg
