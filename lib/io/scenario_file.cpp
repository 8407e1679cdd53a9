#include "io/scenario_file.hpp"

#include <zlib.h>

#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>

#include "io/json_reader.hpp"

namespace radreg {

namespace {

/// One of `names` (the key's allowed strings), as its index; an error naming the key otherwise.
std::size_t choice(JsonObject& o, std::string_view key, const std::vector<std::string>& names, std::size_t def) {
  if (!o.has(key)) return def;
  const std::string v = o.string(key);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (v == names[i]) return i;
  std::string allowed;
  for (const auto& n : names) allowed += (allowed.empty() ? "\"" : ", \"") + n + "\"";
  o.fail(key, "unknown value \"" + v + "\" (expected one of " + allowed + ")");
}

void read_polar_error(JsonObject& p, PolarError& pe, const ScenarioTraffic& traffic) {
  pe.range_offset_m = p.number("range_offset_m", -1e5, 1e5);
  pe.range_gain = p.number("range_gain", 0.5, 2.0);
  pe.azimuth_offset_deg = p.number("azimuth_offset_deg", -180, 180);
  pe.elevation_offset_deg = p.number("elevation_offset_deg", -90, 90);
  pe.time_offset_s = p.number("time_offset_s", -3600, 3600);
  pe.range_sigma_m = p.number("range_sigma_m", 0, 1e5);
  pe.azimuth_sigma_deg = p.number("azimuth_sigma_deg", 0, 90);
  pe.elevation_sigma_deg = p.number("elevation_sigma_deg", 0, 90);
  if (p.has("drift_per_hour")) {
    JsonObject d = p.object("drift_per_hour");
    pe.drift_per_hour.range_offset_m = d.number_or("range_offset_m", 0.0, -1e5, 1e5);
    pe.drift_per_hour.azimuth_offset_deg = d.number_or("azimuth_offset_deg", 0.0, -180, 180);
    pe.drift_per_hour.elevation_offset_deg = d.number_or("elevation_offset_deg", 0.0, -90, 90);
    pe.drift_per_hour.time_offset_s = d.number_or("time_offset_s", 0.0, -3600, 3600);
    d.finish();
  }
  p.each("steps", [&](JsonObject& s) {
    PolarStep st;
    st.at_s = s.number("at_s", 0.0, traffic.duration_s);  // a step after the end would never act
    if (!pe.steps.empty() && !(st.at_s > pe.steps.back().at_s))
      s.fail("at_s", "steps must be in increasing order of at_s");
    auto opt = [&](std::string_view key, double lo, double hi) -> std::optional<double> {
      if (!s.has(key)) return std::nullopt;
      return s.number(key, lo, hi);
    };
    st.range_offset_m = opt("range_offset_m", -1e5, 1e5);
    st.range_gain = opt("range_gain", 0.5, 2.0);
    st.azimuth_offset_deg = opt("azimuth_offset_deg", -180, 180);
    st.elevation_offset_deg = opt("elevation_offset_deg", -90, 90);
    st.time_offset_s = opt("time_offset_s", -3600, 3600);
    if (!st.range_offset_m && !st.range_gain && !st.azimuth_offset_deg && !st.elevation_offset_deg && !st.time_offset_s)
      s.fail("at_s", "a step must name at least one of range_offset_m, range_gain, azimuth_offset_deg, "
                     "elevation_offset_deg, time_offset_s");
    pe.steps.push_back(st);
  }, /*required=*/false);
}

/// radar_error: exactly one of cartesian and polar.
void read_radar_error(JsonObject& e, ScenarioRadar& r, const ScenarioTraffic& traffic) {
  const bool has_c = e.has("cartesian"), has_p = e.has("polar");
  if (has_c == has_p) e.fail("cartesian", "exactly one of 'cartesian' and 'polar' must be given");
  if (has_c) {
    JsonObject c = e.object("cartesian");
    CartesianError ce;
    c.numbers("offset_m", ce.offset_m.data(), 3, -1e5, 1e5);
    c.numbers("noise_sigma_m", ce.noise_sigma_m.data(), 3, 0, 1e5);
    c.numbers("rotation_deg", ce.rotation_deg.data(), 2, 0, 180);
    if (ce.rotation_deg[0] > ce.rotation_deg[1]) c.fail("rotation_deg", "min is greater than max");
    c.finish();
    r.cartesian = ce;
  } else {
    JsonObject p = e.object("polar");
    PolarError pe;
    read_polar_error(p, pe, traffic);
    p.finish();
    r.polar = pe;
  }
  e.finish();
}

/// Every radar.* key (shared/docs/scenarios.md), for "radar" and for each element of "radars".
void read_radar(JsonObject& r, ScenarioRadar& s, std::set<SensorId>& ids) {
  s.id = static_cast<SensorId>(r.integer("id", 0, 0xFFFFFFFFLL));
  if (!ids.insert(s.id).second) r.fail("id", "duplicate radar id " + std::to_string(s.id));
  JsonObject site = r.object("site");
  s.site.lat_deg = site.number("lat_deg", -90, 90);
  s.site.lon_deg = site.number("lon_deg", -180, 180);
  s.site.height_m = site.number("height_m", -500, 9000);
  site.finish();
  s.scan_period_s = r.number("scan_period_s", 0.1, 60);
  s.max_range_m = r.number("max_range_m", 1000, 1e6);
  s.detection_probability = r.number_or("detection_probability", 1.0, 0.0, 1.0);

  s.track_numbers = static_cast<TrackNumbering>(choice(r, "track_numbers", {"radar", "none", "unstable"}, 0));
  if (s.track_numbers == TrackNumbering::kUnstable) {
    if (!r.has("track_number_lifetime_s"))
      r.fail("track_number_lifetime_s", "required when track_numbers is \"unstable\"");
    s.track_number_lifetime_s = r.number("track_number_lifetime_s", 1e-3, 1e9);
  } else if (r.has("track_number_lifetime_s")) {
    r.fail("track_number_lifetime_s", "only meaningful with track_numbers \"unstable\"");
  }
  s.false_alarms_per_scan = r.number_or("false_alarms_per_scan", 0.0, 0.0, 1e4);
  if (r.has("false_alarm_max_elevation_deg") && !(s.false_alarms_per_scan > 0.0))
    r.fail("false_alarm_max_elevation_deg", "only meaningful with false_alarms_per_scan > 0");
  s.false_alarm_max_elevation_deg = r.number_or("false_alarm_max_elevation_deg", 10.0, 0.0, 90.0);
  s.mode_s = r.boolean_or("mode_s", false);
  s.mode_c = r.boolean_or("mode_c", false);
  if (r.has("pressure_altitude_offset_m") && !s.mode_c)
    r.fail("pressure_altitude_offset_m", "only meaningful with mode_c true");
  s.pressure_altitude_offset_m = r.number_or("pressure_altitude_offset_m", 0.0, -2000.0, 2000.0);
  s.elevation = static_cast<ElevationMeasurement>(choice(r, "elevation", {"measured", "none"}, 0));
  s.refraction = static_cast<Refraction>(choice(r, "refraction", {"none", "4/3-earth"}, 0));
  if (r.has("nominal_accuracy")) {
    JsonObject a = r.object("nominal_accuracy");
    NominalAccuracy na;
    na.range_sigma_m = a.number("range_sigma_m", 0.1, 10000);
    na.azimuth_sigma_deg = a.number("azimuth_sigma_deg", 1e-4, 10);
    na.elevation_sigma_deg = a.number("elevation_sigma_deg", 1e-4, 10);
    a.finish();
    s.nominal_accuracy = na;
  }
}

void read_fault(JsonObject& f, AdsbFault& a) {
  if (!f.has("type")) f.fail("type", "required key is missing");
  a.kind = static_cast<AdsbFaultKind>(
      1 + choice(f, "type", {"position_offset", "time_offset", "baro_as_geometric", "degraded", "ghost"}, 0));
  a.flights = static_cast<int>(f.integer("flights", 1, 100000));
  switch (a.kind) {
    case AdsbFaultKind::kPositionOffset:
      f.numbers("offset_m", a.offset_m.data(), 3, -1e6, 1e6);
      break;
    case AdsbFaultKind::kTimeOffset:
      a.offset_s = f.number("offset_s", -3600, 3600);
      break;
    case AdsbFaultKind::kBaroAsGeometric:
      a.baro_offset_m = f.number("offset_m", -2000, 2000);
      break;
    case AdsbFaultKind::kDegraded:
      a.nacp = static_cast<int>(f.integer("nacp", 0, 11));
      a.horizontal_sigma_m = f.number("horizontal_sigma_m", 0, 1e5);
      break;
    case AdsbFaultKind::kGhost:
      f.numbers("shift_m", a.shift_m.data(), 3, -1e6, 1e6);
      break;
    case AdsbFaultKind::kNone:
      break;
  }
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  const nlohmann::json doc = read_json_file(path);
  JsonObject root(doc, path, "");
  Scenario s;
  s.name = root.string("name");
  s.description = root.string("description");
  s.seed = static_cast<std::uint64_t>(root.integer("seed", 0, std::numeric_limits<long long>::max()));
  {
    JsonObject t = root.object("traffic");
    const std::filesystem::path src = t.string("source");
    s.traffic.source = src.is_absolute() ? src.string()
                                         : (std::filesystem::path(path).parent_path() / src).lexically_normal().string();
    s.traffic.start_unix_s = t.number("start_unix_s", 0, 1e10);
    s.traffic.duration_s = t.number("duration_s", 1, 1e7);
    s.traffic.max_tracks = static_cast<int>(t.integer("max_tracks", 1, 100000));
    s.traffic.adsb_period_s = t.number("adsb_period_s", 0.01, 60);
    s.traffic.non_cooperative_share = t.number_or("non_cooperative_share", 0.0, 0.0, 1.0);
    s.traffic.truth_tolerance_m = t.number_or("truth_tolerance_m", 0.0, 0.0, 1e4);
    t.finish();
  }
  std::set<SensorId> ids;
  if (root.has("radars")) {
    if (root.has("radar")) root.fail("radars", "give either 'radar' with 'radar_error', or 'radars', not both");
    if (root.has("radar_error"))
      root.fail("radar_error", "with 'radars', each radar has its own 'radar_error'");
    root.each("radars", [&](JsonObject& r) {
      ScenarioRadar sr;
      read_radar(r, sr, ids);
      JsonObject e = r.object("radar_error");
      read_radar_error(e, sr, s.traffic);
      s.radars.push_back(std::move(sr));
    });
    if (s.radars.empty()) root.fail("radars", "at least one radar is required");
  } else {
    ScenarioRadar sr;
    JsonObject r = root.object("radar");
    read_radar(r, sr, ids);
    r.finish();
    JsonObject e = root.object("radar_error");
    read_radar_error(e, sr, s.traffic);
    s.radars.push_back(std::move(sr));
  }
  {
    JsonObject a = root.object("adsb_error");
    s.adsb_error.horizontal_sigma_m = a.number("horizontal_sigma_m", 0, 1e4);
    s.adsb_error.vertical_sigma_m = a.number("vertical_sigma_m", 0, 1e4);
    s.adsb_error.nacp = static_cast<int>(a.integer_or("nacp", 9, 0, 11));
    a.finish();
  }
  root.each("adsb_faults", [&](JsonObject& f) {
    AdsbFault a;
    read_fault(f, a);
    s.adsb_faults.push_back(a);
  }, /*required=*/false);
  root.finish();
  return s;
}

std::string read_maybe_gzip(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");  // reads plain files transparently too
  if (!f) throw std::runtime_error(path + ": cannot open file");
  std::string out;
  char buf[1 << 16];
  for (;;) {
    const int n = gzread(f, buf, sizeof buf);
    if (n < 0) {
      int err = 0;
      const std::string msg = gzerror(f, &err);
      gzclose(f);
      throw std::runtime_error(path + ": read error: " + msg);
    }
    if (n == 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  gzclose(f);
  return out;
}

SimOutput simulate_file(const Scenario& scenario) {
  const std::string csv = read_maybe_gzip(scenario.traffic.source);
  const auto flights = parse_trajectory_csv(csv, scenario.traffic.start_unix_s,
                                            scenario.traffic.start_unix_s + scenario.traffic.duration_s);
  return simulate(scenario, flights);
}

}  // namespace radreg
