#include "registration/ml_registration.hpp"

#include <cmath>

namespace radreg {
namespace {

// Mean, σ (unbiased) and covariance of the mean of a set of 3-vectors.
template <class F>
void moments(std::span<const MatchedPair> pairs, F residual, MlRegistration& out) {
  out.pairs = pairs.size();
  if (pairs.empty()) return;
  Vec3 mean = Vec3::Zero(), m2 = Vec3::Zero();
  std::size_t k = 0;
  for (const MatchedPair& p : pairs) {  // Welford
    const Vec3 r = residual(p);
    ++k;
    const Vec3 d = r - mean;
    mean += d / static_cast<double>(k);
    m2 += d.cwiseProduct(r - mean);
  }
  out.offset = mean;
  const double n = static_cast<double>(k);
  out.noise_sigma = k > 1 ? Vec3((m2 / (n - 1.0)).cwiseSqrt()) : Vec3(Vec3::Zero());
  out.covariance = Vec3(out.noise_sigma.cwiseAbs2() / n).asDiagonal();
}

}  // namespace

MlRegistration ml_register_polar(std::span<const MatchedPair> pairs) {
  MlRegistration out;
  moments(pairs, [](const MatchedPair& p) {
    const Polar t = enu_to_polar(p.adsb_enu_m);
    return Vec3(p.radar.range_m - t.range_m, wrap_180(p.radar.azimuth_deg - t.azimuth_deg),
                p.radar.elevation_deg - t.elevation_deg);
  }, out);
  out.bias.model = BiasModel::kPolar;
  out.bias.polar.range_offset_m = out.offset[0];
  out.bias.polar.azimuth_offset_deg = out.offset[1];
  out.bias.polar.elevation_offset_deg = out.offset[2];
  return out;
}

MlRegistration ml_register_cartesian(std::span<const MatchedPair> pairs) {
  MlRegistration out;
  moments(pairs, [](const MatchedPair& p) { return Vec3(polar_to_enu(p.radar) - p.adsb_enu_m); },
          out);
  out.bias.model = BiasModel::kRigid;
  out.bias.rigid.translation_m = out.offset;
  return out;
}

}  // namespace radreg
