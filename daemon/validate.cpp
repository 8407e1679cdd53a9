#include "validate.hpp"

#include <cmath>

namespace radreg {

namespace {
Reject check_time(double t, const TimeWindow& w) {
  if (t > w.reference + w.max_future_s) return Reject::kTimeFuture;
  if (t < w.reference - w.max_past_s) return Reject::kTimePast;
  return Reject::kNone;
}
}  // namespace

Reject check_plot(const RadarPlot& p, const TimeWindow& w, double max_range_m) {
  if (!std::isfinite(p.time) || !std::isfinite(p.polar.range_m) || !std::isfinite(p.polar.azimuth_deg) ||
      !std::isfinite(p.polar.elevation_deg) || (p.has_mode_c && !std::isfinite(p.mode_c_height_m)))
    return Reject::kNonFinite;
  if (p.polar.range_m <= 0.0 || p.polar.range_m > max_range_m) return Reject::kRange;
  if (p.polar.azimuth_deg < 0.0 || p.polar.azimuth_deg >= 360.0) return Reject::kAzimuth;
  if (p.polar.elevation_deg < kMinElevationDeg || p.polar.elevation_deg > 90.0) return Reject::kElevation;
  if (static_cast<std::uint8_t>(p.elevation_source) > static_cast<std::uint8_t>(ElevationSource::kNone))
    return Reject::kField;
  if (p.has_address && p.address > kMaxAddress) return Reject::kAddress;
  if (p.has_mode_c && (p.mode_c_height_m < kModeCMinM || p.mode_c_height_m > kModeCMaxM)) return Reject::kModeC;
  return check_time(p.time, w);
}

Reject check_adsb(const AdsbReport& a, const TimeWindow& w) {
  if (!std::isfinite(a.time) || !std::isfinite(a.position.lat_deg) || !std::isfinite(a.position.lon_deg) ||
      !std::isfinite(a.position.height_m))
    return Reject::kNonFinite;
  // NaN is "not reported" for the barometric height and the velocity; infinity is corrupt
  if (std::isinf(a.baro_height_m) || std::isinf(a.vel_east_mps) || std::isinf(a.vel_north_mps) || std::isinf(a.vel_up_mps))
    return Reject::kNonFinite;
  if (std::abs(a.position.lat_deg) > 90.0 || std::abs(a.position.lon_deg) > 180.0 ||
      a.position.height_m < -1000.0 || a.position.height_m > 30000.0 ||
      (!std::isnan(a.baro_height_m) && (a.baro_height_m < -1000.0 || a.baro_height_m > 30000.0)))
    return Reject::kPosition;
  if (a.icao24 > kMaxAddress) return Reject::kAddress;
  if (std::hypot(a.vel_east_mps, a.vel_north_mps) > kMaxGroundSpeedMps || std::abs(a.vel_up_mps) > kMaxVerticalRateMps)
    return Reject::kVelocity;  // (false with NaN: not reported)
  if (a.nacp > kMaxNacp || a.nic > kMaxNic) return Reject::kIntegrity;
  return check_time(a.time, w);
}

}  // namespace radreg
