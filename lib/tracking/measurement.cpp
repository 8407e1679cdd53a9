#include "tracking/measurement.hpp"

#include <numbers>

namespace radreg {

ConvertedMeasurement convert_measurement(const Polar& z, const MeasurementNoise& noise) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  ConvertedMeasurement c;
  c.z = polar_to_enu(z);
  const Mat3 j = polar_to_enu_jacobian(z);
  const double sr = noise.range_sigma_m;
  const double sa = noise.azimuth_sigma_deg * kDeg;
  const double se = noise.elevation_sigma_deg * kDeg;
  const Eigen::Vector3d var(sr * sr, sa * sa, se * se);
  c.R.noalias() = j * var.asDiagonal() * j.transpose();
  c.R = 0.5 * (c.R + c.R.transpose());
  return c;
}

}  // namespace radreg
