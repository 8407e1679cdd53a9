#include "asterix/track_out.hpp"

#include <algorithm>
#include <cmath>

#include "geo/frames.hpp"

namespace radreg::asterix {

namespace {
constexpr std::uint32_t kNumbers = 65536;  // I062/040 is 16 bits; 0 is never assigned
constexpr double kMaxAge = 63.75;          // I062/290 one-octet ages, LSB 1/4 s

/// UTC time of day, rounded to the I062/070 LSB (1/128 s) and kept in [0, 86400).
double time_of_day(Time t) {
  double tod = t - 86400.0 * std::floor(t / 86400.0);
  tod = std::round(tod * 128.0) / 128.0;
  return tod >= 86400.0 ? tod - 86400.0 : tod;
}
}  // namespace

void SystemTrackNumbers::release_silent(Time now) {
  // a sweep at most every tenth of the release time keeps assign() cheap on average
  if (last_sweep_ && now - *last_sweep_ < 0.1 * release_after_s_) return;
  last_sweep_ = now;
  for (auto it = by_key_.begin(); it != by_key_.end();) {
    if (now - it->second.last > release_after_s_) {
      used_[it->second.number] = false;
      it = by_key_.erase(it);
    } else {
      ++it;
    }
  }
}

std::optional<SystemTrackNumbers::Assigned> SystemTrackNumbers::assign(const FilteredTrack& t) {
  release_silent(t.time);
  const Key key{t.sensor, t.track_number, t.number_owner};
  if (auto it = by_key_.find(key); it != by_key_.end()) {
    it->second.last = std::max(it->second.last, t.time);
    return Assigned{it->second.number, false, it->second.started};
  }
  // the next free number after the last one given: a released number comes back last
  for (std::uint32_t k = 0; k < kNumbers - 1; ++k) {
    const std::uint32_t n = 1 + (next_ - 1 + k) % (kNumbers - 1);
    if (used_[n]) continue;
    used_[n] = true;
    next_ = n % (kNumbers - 1) + 1;
    by_key_.emplace(key, Entry{static_cast<std::uint16_t>(n), t.time, t.time});
    return Assigned{static_cast<std::uint16_t>(n), true, t.time};
  }
  return std::nullopt;
}

Eigen::Vector2d velocity_at_target(const FilteredTrack& t) {
  // The site S solves ecef(position) = S + R(S) * enu, R(S) the site's ENU -> ECEF rotation,
  // which depends on S only through its latitude and longitude: a fixed point reached in a few
  // steps (the first guess, the target itself, is off by the range; each step divides the
  // error of R by ~ Earth radius / range).
  const Vec3 target = geodetic_to_ecef(t.position);
  Geodetic site = t.position;
  for (int i = 0; i < 4; ++i) site = ecef_to_geodetic(target - RadarFrame(site).enu_to_ecef_rotation() * t.enu_m);
  const Mat3 site_to_ecef = RadarFrame(site).enu_to_ecef_rotation();
  const Mat3 target_to_ecef = RadarFrame(t.position).enu_to_ecef_rotation();
  const Vec3 v = target_to_ecef.transpose() * (site_to_ecef * t.vel_enu_mps);
  return {v.x(), v.y()};
}

cat062::Record to_cat062(const FilteredTrack& t, const TrackOutConfig& c, const SystemTrackNumbers::Assigned& n) {
  cat062::Record r;
  r.data_source = c.sdps;
  r.service_id = c.service_id;
  r.time_of_track_s = time_of_day(t.time);
  r.position = cat062::Position{t.position.lat_deg, t.position.lon_deg};
  const Eigen::Vector2d v = velocity_at_target(t);
  r.velocity = cat062::XY{v.x(), v.y()};
  r.track_number = n.number;
  if (t.associated || t.has_address) {
    cat062::AircraftDerivedData a;
    a.address = (t.associated ? t.icao24 : t.address) & 0xFFFFFFu;
    r.aircraft = a;
  }
  cat062::TrackStatus s;
  s.mon = true;   // one radar's track
  s.cnf = false;  // confirmed: radregd publishes confirmed tracks only
  s.tsb = n.first;
  r.status = s;
  cat062::UpdateAges ages;
  ages.track_s = std::clamp(std::round((t.time - n.started) * 4.0) / 4.0, 0.0, kMaxAge);
  r.update_ages = ages;
  return r;
}

}  // namespace radreg::asterix
