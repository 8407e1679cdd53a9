#include "errormodel/residuals.hpp"

#include "geo/frames.hpp"

namespace radreg {

PolarResidual residual(const MatchedPair& pair) {
  PolarResidual r;
  r.sensor = pair.sensor;
  r.track_number = pair.track_number;
  r.icao24 = pair.icao24;
  r.time = pair.time;
  r.adsb = enu_to_polar(pair.adsb_enu_m);
  r.range_m = pair.radar.range_m - r.adsb.range_m;
  r.azimuth_deg = wrap_180(pair.radar.azimuth_deg - r.adsb.azimuth_deg);
  r.elevation_deg = pair.radar.elevation_deg - r.adsb.elevation_deg;
  return r;
}

std::vector<PolarResidual> residuals(std::span<const MatchedPair> pairs) {
  std::vector<PolarResidual> out;
  out.reserve(pairs.size());
  for (const auto& p : pairs) out.push_back(residual(p));
  return out;
}

std::vector<double> component(std::span<const PolarResidual> r, ResidualComponent which) {
  std::vector<double> out;
  out.reserve(r.size());
  for (const auto& x : r) {
    switch (which) {
      case ResidualComponent::kRange: out.push_back(x.range_m); break;
      case ResidualComponent::kAzimuth: out.push_back(x.azimuth_deg); break;
      case ResidualComponent::kElevation: out.push_back(x.elevation_deg); break;
    }
  }
  return out;
}

}  // namespace radreg
