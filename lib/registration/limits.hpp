// The plausible range of a bias: what any estimate (fresh from the estimator, restored from the
// state file, received from elsewhere) must satisfy before radreg applies it. Outside these limits
// a "bias" is a fault (a diverged fit, a corrupt or forged file), never a radar's real error.
// Defaults are generous for real radars (a 2° north misalignment, 3 km of range offset, 1 % of
// gain, 10 s of time-stamp offset are far beyond anything a maintained radar shows).
#pragma once

#include <optional>
#include <string>

#include "types/bias.hpp"

namespace radreg {

struct BiasLimits {
  double max_rotation_deg = 2.0;        ///< rigid: rotation angle
  double max_translation_m = 5000.0;    ///< rigid: each translation component
  double max_range_offset_m = 3000.0;   ///< polar
  double max_gain_error = 0.01;         ///< polar: |range_gain − 1|
  double max_azimuth_offset_deg = 2.0;  ///< polar
  double max_elevation_offset_deg = 2.0;
  double max_time_offset_s = 10.0;
};

/// nullopt when `b` is a proper, finite bias within `limits` (both models' parameters are checked,
/// whichever is applied); else what is wrong, e.g. "rigid rotation is a reflection (det -1)".
std::optional<std::string> check_bias(const Bias& b, const BiasLimits& limits = {});

}  // namespace radreg
