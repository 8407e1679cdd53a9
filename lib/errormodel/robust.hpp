// Robust summary of a sample (e.g. one residual component): location and noise level that a few
// gross errors (wrong associations, outliers) do not move.
#pragma once

#include <cstddef>
#include <span>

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

/// Median of the finite values (0 when there are none).
double median(std::span<const double> x);
/// 1.4826 x median absolute deviation of the finite values.
double mad_sigma(std::span<const double> x);

}  // namespace radreg
