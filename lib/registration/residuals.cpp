#include "registration/residuals.hpp"

#include <cmath>

#include "geo/correction.hpp"

namespace radreg {

Vec3 corrected_residual_enu(const MatchedPair& p, const Bias& bias) {
  const Corrected c = correct(bias, p.time, p.radar);
  const Vec3 truth = p.adsb_enu_m + (c.time - p.time) * p.adsb_vel_enu_mps;
  return polar_to_enu(c.polar) - truth;
}

ResidualStats residual_stats(const PairSubset& pairs, const Bias& bias) {
  ResidualStats s;
  s.pairs = pairs.size();
  if (pairs.empty()) return s;
  double ss = 0.0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const MatchedPair& p = pairs[i];
    const Corrected c = correct(bias, p.time, p.radar);
    const Vec3 truth = p.adsb_enu_m + (c.time - p.time) * p.adsb_vel_enu_mps;
    const Polar t = enu_to_polar(truth);
    const double dr = c.polar.range_m - t.range_m;
    const double da = wrap_180(c.polar.azimuth_deg - t.azimuth_deg);
    const double de = c.polar.elevation_deg - t.elevation_deg;
    s.range_mae_m += std::abs(dr);
    s.azimuth_mae_deg += std::abs(da);
    s.elevation_mae_deg += std::abs(de);
    s.range_mean_m += dr;
    s.azimuth_mean_deg += da;
    s.elevation_mean_deg += de;
    ss += (polar_to_enu(c.polar) - truth).squaredNorm();
  }
  const double inv = 1.0 / static_cast<double>(pairs.size());
  s.range_mae_m *= inv;
  s.azimuth_mae_deg *= inv;
  s.elevation_mae_deg *= inv;
  s.range_mean_m *= inv;
  s.azimuth_mean_deg *= inv;
  s.elevation_mean_deg *= inv;
  s.enu_rms_m = std::sqrt(ss * inv);
  return s;
}

}  // namespace radreg
