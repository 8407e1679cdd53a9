// Robust statistics, the one home of them in radreg: location and noise level of a sample (e.g.
// one residual component) that a few gross errors (wrong associations, outliers) do not move,
// and the Huber weights of the robust estimators. Every function ignores non-finite values.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

namespace radreg {

struct RobustSummary {
  std::size_t n = 0;           ///< finite values used (NaN/inf are ignored)
  double median = 0.0;
  double mad = 0.0;            ///< median absolute deviation from the median
  double mad_sigma = 0.0;      ///< 1.4826 x MAD: the standard deviation if the bulk is Gaussian
  double q25 = 0.0, q75 = 0.0; ///< quartiles (linear interpolation between order statistics)
  double mean = 0.0;           ///< plain mean and standard deviation, for comparison
  double stddev = 0.0;
  /// Mean and standard deviation of the values within 3 mad_sigma of the median, the latter
  /// divided by 0.9866 (the standard deviation of a unit normal truncated at ±3) so that it
  /// estimates sigma for Gaussian data; more efficient than mad_sigma, still robust.
  double clipped_mean = 0.0;
  double clipped_sigma = 0.0;
  std::size_t clipped_n = 0;
};

/// Robust summary of the finite values of x. n = 0 (all fields 0) for no finite value.
RobustSummary robust_summary(std::span<const double> x);

/// 1 / Φ⁻¹(3/4): MAD × this is the standard deviation of a normal sample.
inline constexpr double kMadToSigma = 1.482602218505602;

/// Median of the finite values (0 when there are none).
double median(std::span<const double> x);
/// kMadToSigma × median absolute deviation of the finite values (0 when there are none).
double mad_sigma(std::span<const double> x);
/// The same without allocating once `scratch` has grown (the estimators' inner loops).
double mad_sigma(std::span<const double> x, std::vector<double>& scratch);
/// Standard deviation about a known `centre` (e.g. 0 for differences of noise), 3-sigma clipped
/// and iterated: starting from the MAD sigma about `centre`, `iterations` times the RMS of the
/// finite values within 3 sigma of `centre`, divided by 0.9866 (the standard deviation of a unit
/// normal truncated at ±3). As robust as the MAD against gross errors, and about as efficient as
/// a plain standard deviation on Gaussian data (the MAD is 37 % efficient). 0 for no finite value.
double clipped_sigma_about(std::span<const double> x, double centre, int iterations = 3);
/// Median of the finite values of v, reordering v (it keeps only them). 0 when there are none.
double median_inplace(std::vector<double>& v);

/// Huber IRLS weight ψ(u)/u for a normalised residual u: 1 inside ±k, k/|u| outside.
inline double huber_weight(double u, double k) {
  return k / std::max(std::abs(u), k);  // branchless: the sign of u is unpredictable
}

/// Huber loss ρ(u): u²/2 inside ±k, k(|u| − k/2) outside.
inline double huber_loss(double u, double k) {
  const double a = u < 0.0 ? -u : u;
  return a <= k ? 0.5 * a * a : k * (a - 0.5 * k);
}

}  // namespace radreg
