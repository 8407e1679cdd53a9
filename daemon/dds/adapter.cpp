#include "dds/adapter.hpp"

#include "geo/so3.hpp"


#include <cmath>

namespace radreg::dds {

RadarPlot from_msg(const msg::RadarPlot& m) {
  RadarPlot p;
  p.sensor = m.sensor_id();
  p.has_track_number = m.has_track_number();
  p.track_number = m.track_number();
  p.time = m.time_unix_s();
  p.polar = {m.range_m(), m.azimuth_deg(), m.elevation_deg()};
  p.elevation_source = static_cast<ElevationSource>(m.elevation_source());  // range checked by check_plot
  p.has_address = m.has_address();
  p.address = m.address();
  p.has_mode_c = m.has_mode_c();
  p.mode_c_height_m = m.has_mode_c() ? m.mode_c_height_m() : kNaN;
  p.has_mode_3a = m.has_mode_3a();
  p.mode_3a = m.mode_3a();
  return p;
}

msg::RadarPlot to_msg(const RadarPlot& p) {
  msg::RadarPlot m;
  m.sensor_id(p.sensor);
  m.has_track_number(p.has_track_number);
  m.track_number(p.track_number);
  m.time_unix_s(p.time);
  m.range_m(p.polar.range_m);
  m.azimuth_deg(p.polar.azimuth_deg);
  m.elevation_deg(p.polar.elevation_deg);
  m.elevation_source(static_cast<std::uint8_t>(p.elevation_source));
  m.has_address(p.has_address);
  m.address(p.address);
  m.has_mode_c(p.has_mode_c);
  m.mode_c_height_m(p.has_mode_c ? p.mode_c_height_m : 0.0);
  m.has_mode_3a(p.has_mode_3a);
  m.mode_3a(p.mode_3a);
  return m;
}

AdsbReport from_msg(const msg::AdsbReport& m) {
  AdsbReport a;
  a.icao24 = m.icao24();
  a.callsign = m.callsign().to_string();
  while (!a.callsign.empty() && a.callsign.back() == ' ') a.callsign.pop_back();
  a.time = m.time_unix_s();
  a.position = {m.lat_deg(), m.lon_deg(), m.geometric_height_m()};
  a.baro_height_m = m.has_baro_height() ? m.baro_height_m() : kNaN;
  if (m.has_velocity()) {
    a.vel_east_mps = m.vel_east_mps();
    a.vel_north_mps = m.vel_north_mps();
    a.vel_up_mps = m.vel_up_mps();
  }
  a.nacp = m.nacp();
  a.nic = m.nic();
  return a;
}

msg::AdsbReport to_msg(const AdsbReport& a) {
  msg::AdsbReport m;
  m.icao24(a.icao24);
  m.callsign(a.callsign.substr(0, 8));
  m.time_unix_s(a.time);
  m.lat_deg(a.position.lat_deg);
  m.lon_deg(a.position.lon_deg);
  m.geometric_height_m(a.position.height_m);
  m.has_baro_height(!std::isnan(a.baro_height_m));
  m.baro_height_m(std::isnan(a.baro_height_m) ? 0.0 : a.baro_height_m);
  const bool vel = !std::isnan(a.vel_east_mps) && !std::isnan(a.vel_north_mps) && !std::isnan(a.vel_up_mps);
  m.has_velocity(vel);
  m.vel_east_mps(vel ? a.vel_east_mps : 0.0);
  m.vel_north_mps(vel ? a.vel_north_mps : 0.0);
  m.vel_up_mps(vel ? a.vel_up_mps : 0.0);
  m.nacp(a.nacp);
  m.nic(a.nic);
  return m;
}

void to_msg(const FilteredTrack& t, double plot_received_unix_s, msg::FilteredTrack& m) {
  m.sensor_id(t.sensor);
  m.track_number(t.track_number);
  m.number_owner(static_cast<std::uint8_t>(t.number_owner));
  m.time_unix_s(t.time);
  m.lat_deg(t.position.lat_deg);
  m.lon_deg(t.position.lon_deg);
  m.height_m(t.position.height_m);
  for (int i = 0; i < 3; ++i) {
    m.enu_m()[static_cast<std::size_t>(i)] = t.enu_m[i];
    m.vel_enu_mps()[static_cast<std::size_t>(i)] = t.vel_enu_mps[i];
  }
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) m.cov_enu()[static_cast<std::size_t>(r * 6 + c)] = t.cov(r, c);
  m.range_m(t.polar.range_m);
  m.azimuth_deg(t.polar.azimuth_deg);
  m.elevation_deg(t.polar.elevation_deg);
  m.has_address(t.has_address);
  m.address(t.address);
  m.associated(t.associated);
  m.icao24(t.icao24);
  m.bias_version(t.bias_version);
  m.plot_received_unix_s(plot_received_unix_s);
}

FilteredTrack from_msg(const msg::FilteredTrack& m) {
  FilteredTrack t;
  t.sensor = m.sensor_id();
  t.track_number = m.track_number();
  t.number_owner = m.number_owner() == 1 ? NumberOwner::kRadreg : NumberOwner::kRadar;
  t.time = m.time_unix_s();
  t.position = {m.lat_deg(), m.lon_deg(), m.height_m()};
  for (int i = 0; i < 3; ++i) {
    t.enu_m[i] = m.enu_m()[static_cast<std::size_t>(i)];
    t.vel_enu_mps[i] = m.vel_enu_mps()[static_cast<std::size_t>(i)];
  }
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) t.cov(r, c) = m.cov_enu()[static_cast<std::size_t>(r * 6 + c)];
  t.polar = {m.range_m(), m.azimuth_deg(), m.elevation_deg()};
  t.has_address = m.has_address();
  t.address = m.address();
  t.associated = m.associated();
  t.icao24 = m.icao24();
  t.bias_version = m.bias_version();
  return t;
}

msg::BiasEstimate to_msg(const BiasEstimate& b) {
  msg::BiasEstimate m;
  m.sensor_id(b.sensor);
  m.version(b.version);
  m.computed_unix_s(b.computed);
  m.valid_from_unix_s(b.valid_from);
  m.valid_to_unix_s(b.valid_to);
  m.applied_model(static_cast<std::uint8_t>(b.bias.model));
  m.method(b.method.substr(0, 32));
  auto& r = m.rigid();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.rotation()[static_cast<std::size_t>(i * 3 + j)] = b.bias.rigid.rotation(i, j);
  const Eigen::Vector3d rv = so3::log_deg(b.bias.rigid.rotation);
  for (std::size_t i = 0; i < 3; ++i) {
    r.translation_m()[i] = b.bias.rigid.translation_m[static_cast<int>(i)];
    r.rotation_vector_deg()[i] = rv[static_cast<int>(i)];
  }
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) r.cov()[static_cast<std::size_t>(i * 6 + j)] = b.rigid_cov(i, j);
  for (std::size_t i = 0; i < 6; ++i) r.sqrt_crlb()[i] = b.rigid_sqrt_crlb[i];
  auto& p = m.polar();
  p.range_offset_m(b.bias.polar.range_offset_m);
  p.range_gain(b.bias.polar.range_gain);
  p.azimuth_offset_deg(b.bias.polar.azimuth_offset_deg);
  p.elevation_offset_deg(b.bias.polar.elevation_offset_deg);
  p.time_offset_s(b.bias.polar.time_offset_s);
  for (std::size_t i = 0; i < kPolarParams; ++i) {
    p.sigma()[i] = b.polar_sigma[i];
    p.sqrt_crlb()[i] = b.polar_sqrt_crlb[i];
    p.held()[i] = b.polar_held[i];
  }
  m.tracks_used(b.tracks_used);
  m.points_used(b.points_used);
  m.residual_before_m(b.residual_before_m);
  m.residual_after_m(b.residual_after_m);
  for (const auto& x : b.excluded_flights) {
    if (m.excluded_flights().size() >= 256) break;
    msg::ExcludedFlight f;
    f.icao24(x.icao24);
    f.reason(x.reason.substr(0, 24));
    f.pairs(x.pairs);
    m.excluded_flights().push_back(f);
  }
  return m;
}

BiasEstimate from_msg(const msg::BiasEstimate& m) {
  BiasEstimate b;
  b.sensor = m.sensor_id();
  b.version = m.version();
  b.computed = m.computed_unix_s();
  b.valid_from = m.valid_from_unix_s();
  b.valid_to = m.valid_to_unix_s();
  b.method = m.method().to_string();
  b.bias.model = static_cast<BiasModel>(m.applied_model());
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) b.bias.rigid.rotation(i, j) = m.rigid().rotation()[static_cast<std::size_t>(i * 3 + j)];
  for (int i = 0; i < 3; ++i) b.bias.rigid.translation_m[i] = m.rigid().translation_m()[static_cast<std::size_t>(i)];
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) b.rigid_cov(i, j) = m.rigid().cov()[static_cast<std::size_t>(i * 6 + j)];
  for (std::size_t i = 0; i < 6; ++i) b.rigid_sqrt_crlb[i] = m.rigid().sqrt_crlb()[i];
  const auto& p = m.polar();
  b.bias.polar = {p.range_offset_m(), p.range_gain(), p.azimuth_offset_deg(), p.elevation_offset_deg(), p.time_offset_s()};
  for (std::size_t i = 0; i < kPolarParams; ++i) {
    b.polar_sigma[i] = p.sigma()[i];
    b.polar_sqrt_crlb[i] = p.sqrt_crlb()[i];
    b.polar_held[i] = p.held()[i];
  }
  b.tracks_used = m.tracks_used();
  b.points_used = m.points_used();
  b.residual_before_m = m.residual_before_m();
  b.residual_after_m = m.residual_after_m();
  for (const auto& f : m.excluded_flights()) b.excluded_flights.push_back({f.icao24(), f.reason().to_string(), f.pairs()});
  return b;
}

}  // namespace radreg::dds
