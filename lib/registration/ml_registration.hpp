// Baseline [6]: maximum-likelihood registration without a filter.
//
// With ADS-B taken as truth and independent Gaussian radar noise per axis, the ML estimate of
// constant per-axis offsets is the least-squares one: the mean residual per axis, with the noise σ
// estimated from the residual spread and covariance σ²/N. Two variants:
//  * `ml_register_polar` (the classic one, [6]): range, azimuth and elevation offsets in the
//    radar's polar frame (gain 1, no time offset) → a PolarBias;
//  * `ml_register_cartesian`: the ENU offset vector (a rigid bias with R = I) → a RigidBias.
// Plain (non-robust) least squares, no filter and no model choice: that is the baseline.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>

#include "geo/frames.hpp"
#include "types/bias.hpp"
#include "types/pairs.hpp"

namespace radreg {

struct MlRegistration {
  Bias bias;                           ///< kPolar (polar variant) or kRigid (Cartesian variant)
  /// Polar: (range m, azimuth deg, elevation deg); Cartesian: (E, N, U) m.
  Vec3 offset = Vec3::Zero();
  Mat3 covariance = Mat3::Zero();      ///< of `offset`, diag(σ²/N)
  Vec3 noise_sigma = Vec3::Zero();     ///< per axis, same units as `offset`
  std::size_t pairs = 0;
};

MlRegistration ml_register_polar(std::span<const MatchedPair> pairs);
MlRegistration ml_register_cartesian(std::span<const MatchedPair> pairs);

}  // namespace radreg
