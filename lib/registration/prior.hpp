// What registration may know beforehand: the radar's nominal (specified) accuracy and the scale of
// the bias it might have. Never the true bias or the true noise: those are estimated from data.
#pragma once

#include <cmath>
#include <numbers>

#include "types/bias.hpp"
#include "types/samples.hpp"

namespace radreg {

/// Prior scale (one standard deviation) of each polar bias parameter: how large it might be.
/// Used to normalise the information matrix (observability) and as the uncertainty of a
/// parameter that is held at its prior.
struct PolarPriorScale {
  double range_offset_m = 300.0;
  double range_gain = 1e-3;          ///< of (gain − 1), dimensionless
  double azimuth_offset_deg = 0.5;
  double elevation_offset_deg = 0.5;
  double time_offset_s = 2.0;
};

struct Prior {
  // Nominal (specified) random error of one radar plot, 1σ, in the radar's polar terms.
  double range_sigma_m = 60.0;
  double azimuth_sigma_deg = 0.2;
  double elevation_sigma_deg = 0.3;
  /// Extra isotropic Cartesian error per axis (m, 1σ), e.g. for a radar specified in metres.
  double cartesian_sigma_m = 0.0;

  /// Prior mean of the polar bias (what a held parameter is held at) and its scale.
  PolarBias polar_mean;
  PolarPriorScale polar_scale;

  /// Prior scale of the rigid bias: rotation angle (deg) and translation per axis (m).
  double rotation_scale_deg = 1.0;
  double translation_scale_m = 2000.0;
};

/// Nominal 1σ error per ENU axis (m) of a plot at slant range `range_m`, elevation
/// `elevation_deg`: the polar accuracy spread over three axes, plus the Cartesian term.
inline double nominal_axis_sigma_m(const Prior& p, double range_m, double elevation_deg) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const double ce = std::cos(elevation_deg * kDeg);
  const double a = range_m * ce * p.azimuth_sigma_deg * kDeg;
  const double e = range_m * p.elevation_sigma_deg * kDeg;
  return std::sqrt((p.range_sigma_m * p.range_sigma_m + a * a + e * e) / 3.0 +
                   p.cartesian_sigma_m * p.cartesian_sigma_m);
}

}  // namespace radreg
