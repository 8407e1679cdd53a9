// Converted polar measurements: how every tracking filter of radreg turns a radar plot into a
// linear position measurement in the radar-centred ENU frame (conventions: types/samples.hpp).
//
//   z = polar_to_enu(measurement)                                    (ENU, metres)
//   R = J · diag(σ_r², σ_az², σ_el²) · Jᵀ,  J = polar_to_enu_jacobian(measurement)
//
// with σ_az, σ_el in radians inside R (the Jacobian is per radian). The Jacobian is evaluated at
// the measurement (the only point the filter knows without iterating). The conversion bias of the
// unbiased-converted-measurement literature, r·(1 − exp(−σ²/2)), is < 1 m for σ ≤ 0.2° and
// r ≤ 250 km, far below σ_r: it is not compensated. The radar's systematic error has already been
// removed by `correct()` (geo/correction.hpp) before a measurement reaches a filter.
#pragma once

#include <Eigen/Core>

#include "geo/frames.hpp"
#include "types/samples.hpp"

namespace radreg {

/// Standard deviations of a radar's random measurement error (one sigma, zero mean).
struct MeasurementNoise {
  double range_sigma_m = 0.0;       ///< slant range, metres
  double azimuth_sigma_deg = 0.0;   ///< azimuth, degrees
  double elevation_sigma_deg = 0.0; ///< elevation, degrees
  bool operator==(const MeasurementNoise&) const = default;
};

/// What every filter is fed (tracking/filter.hpp): one corrected plot (bias already removed) with
/// the noise the filter should assume for it.
struct Measurement {
  Time time = 0.0;         ///< the plot's (corrected) measurement time
  Polar polar;             ///< the corrected polar measurement
  MeasurementNoise noise;  ///< its random error, 1σ per polar axis
};

/// A polar measurement converted into the radar's ENU frame.
struct ConvertedMeasurement {
  Vec3 z = Vec3::Zero(); ///< ENU position, metres
  Mat3 R = Mat3::Zero(); ///< ENU covariance, m²
};

/// Converts one polar measurement and its noise into (z, R) as stated at the top of this header.
ConvertedMeasurement convert_measurement(const Polar& z, const MeasurementNoise& noise);

}  // namespace radreg
