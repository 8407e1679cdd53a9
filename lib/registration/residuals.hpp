// Residuals of matched pairs after a bias is removed (geo/correction.hpp: correct): the corrected
// radar measurement against the ADS-B position at the corrected time (ADS-B shifted along its
// velocity by corrected − reported time), in the radar's polar terms and in ENU metres.
#pragma once

#include <cstddef>
#include <span>

#include "geo/frames.hpp"
#include "registration/pair_subset.hpp"
#include "types/bias.hpp"
#include "types/pairs.hpp"

namespace radreg {

struct ResidualStats {
  std::size_t pairs = 0;
  double range_mae_m = 0.0;         ///< mean |corrected − ADS-B| range, m
  double azimuth_mae_deg = 0.0;
  double elevation_mae_deg = 0.0;
  double range_mean_m = 0.0;        ///< signed means (the remaining systematic part)
  double azimuth_mean_deg = 0.0;
  double elevation_mean_deg = 0.0;
  double enu_rms_m = 0.0;           ///< RMS of the 3-D ENU residual, m
};

/// ENU residual (m) of one pair: corrected radar position − ADS-B at the corrected time.
Vec3 corrected_residual_enu(const MatchedPair& pair, const Bias& bias);

ResidualStats residual_stats(const PairSubset& pairs, const Bias& bias);

}  // namespace radreg
