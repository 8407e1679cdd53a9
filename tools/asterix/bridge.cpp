#include "asterix/bridge.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <set>
#include <sstream>

#include "asterix/time_of_day.hpp"
#include "io/json_reader.hpp"

namespace radreg::bridge {

namespace ax = radreg::asterix;

std::string source_name(std::uint8_t sac, std::uint8_t sic) {
  return std::to_string(sac) + "/" + std::to_string(sic);
}

namespace {
std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return static_cast<char>(std::toupper(ch)); });
  return s;
}

/// "cat048": the prefix of a category's counters.
std::string category_counter(int category) {
  std::ostringstream n;
  n << "cat" << std::setw(3) << std::setfill('0') << category;
  return n.str();
}
}  // namespace

// ---------------------------------------------------------------------------------------------
// Configuration

std::optional<Time> parse_date(const std::string& s) {
  if (s.size() != 10 || s[4] != '-' || s[7] != '-') return std::nullopt;
  for (std::size_t i : {0, 1, 2, 3, 5, 6, 8, 9})
    if (s[i] < '0' || s[i] > '9') return std::nullopt;
  const int y = std::stoi(s.substr(0, 4));
  const unsigned m = static_cast<unsigned>(std::stoi(s.substr(5, 2)));
  const unsigned d = static_cast<unsigned>(std::stoi(s.substr(8, 2)));
  const std::chrono::year_month_day ymd{std::chrono::year{y}, std::chrono::month{m}, std::chrono::day{d}};
  if (!ymd.ok()) return std::nullopt;
  const auto days = std::chrono::sys_days{ymd}.time_since_epoch().count();
  return static_cast<Time>(days) * ax::kSecondsPerDay;
}

BridgeConfig load_bridge_config(const std::string& path) {
  const nlohmann::json doc = read_json_file(path);
  JsonObject root(doc, path, "");
  BridgeConfig c;
  c.source_file = path;
  if (root.has("dds")) {
    JsonObject d = root.object("dds");
    c.domain_id = static_cast<int>(d.integer_or("domain_id", c.domain_id, 0, 232));
    c.profiles_file = d.string_or("profiles_file", c.profiles_file);
    c.participant_profile = d.string_or("participant_profile", c.participant_profile);
    d.finish();
  }
  if (root.has("date")) {
    c.date = root.string("date");
    if (!parse_date(*c.date)) root.fail("date", "expected a UTC date \"YYYY-MM-DD\", got \"" + *c.date + "\"");
  }
  std::set<std::uint32_t> sources;
  std::set<SensorId> ids;
  root.each("radars", [&](JsonObject& r) {
    BridgeRadar b;
    b.sac = static_cast<std::uint8_t>(r.integer("sac", 0, 255));
    b.sic = static_cast<std::uint8_t>(r.integer("sic", 0, 255));
    if (!sources.insert(ax::DataSourceId{b.sac, b.sic}.key()).second)
      r.fail("sic", "duplicate SAC/SIC " + source_name(b.sac, b.sic));
    auto [entry, s] = read_radar_entry(r, ids);
    b.id = entry.id;
    b.name = entry.name;
    b.site = entry.site;
    b.geoid_undulation_m = s.number_or("geoid_undulation_m", 0.0, -120, 120);
    s.finish();
    c.radars.push_back(b);
  });
  if (c.radars.empty()) root.fail("radars", "at least one radar is required");
  root.finish();
  if (!c.profiles_file.empty() && std::filesystem::path(c.profiles_file).is_relative())
    c.profiles_file =
        (std::filesystem::path(path).parent_path() / c.profiles_file).lexically_normal().string();
  return c;
}

// ---------------------------------------------------------------------------------------------
// Geometry and time

std::optional<double> elevation_from_height(const RadarFrame& frame, double range_m, double azimuth_deg,
                                            double height_m) {
  if (!(range_m > 0.0) || !std::isfinite(azimuth_deg) || !std::isfinite(height_m)) return std::nullopt;
  auto h = [&](double el) { return frame.polar_to_geodetic(Polar{range_m, azimuth_deg, el}).height_m; };
  // The height of the point at a fixed slant range grows monotonically with the elevation.
  double lo = -90.0, hi = 90.0;
  const double h_lo = h(lo), h_hi = h(hi);
  if (height_m < h_lo || height_m > h_hi) return std::nullopt;
  constexpr double kDeg = M_PI / 180.0;
  double el = std::asin(std::clamp((height_m - frame.site().height_m) / range_m, -1.0, 1.0)) / kDeg;
  for (int it = 0; it < 100; ++it) {
    const double err = h(el) - height_m;
    if (err > 0) hi = el;
    else lo = el;
    if (std::abs(err) < 1e-6 || hi - lo < 1e-9) break;
    // dh/d(el) ~ range * cos(el) (per radian); fall back to bisection outside the bracket.
    const double slope = range_m * std::cos(el * kDeg) * kDeg;
    double next = slope > 1e-9 ? el - err / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    el = next;
  }
  return el;
}

std::optional<Time> TodResolver::resolve(double tod_s, std::optional<Time> external_reference) {
  if (!std::isfinite(tod_s)) return std::nullopt;
  Time t;
  if (date_) {
    t = last_ ? ax::resolve_time_of_day(tod_s, *last_) : *date_ + tod_s;
  } else if (external_reference && std::isfinite(*external_reference)) {
    t = ax::resolve_time_of_day(tod_s, *external_reference);
  } else {
    return std::nullopt;
  }
  if (last_ && ax::utc_midnight(t) != ax::utc_midnight(*last_)) ++day_changes_;
  last_ = t;
  return t;
}

// ---------------------------------------------------------------------------------------------
// Bridge

Bridge::Bridge(const BridgeConfig& cfg, std::optional<Time> date_midnight, std::ostream& log)
    : tod_(date_midnight), log_(log) {
  for (const BridgeRadar& r : cfg.radars)
    sites_.emplace(ax::DataSourceId{r.sac, r.sic}.key(), Site{r, RadarFrame(r.site)});
}

void Bridge::warn(const std::string& reason, const std::string& message) {
  const std::uint64_t n = ++warned_[reason];
  bool show = n <= 3;
  for (std::uint64_t p = 10; !show && p <= n; p *= 10) show = (n == p);
  if (show) log_ << "radreg-asterix: " << message << " [" << reason << ": " << n << " so far]\n";
}

void Bridge::drop(const char* cat, const std::string& reason, const std::string& detail) {
  const std::string name = std::string(cat) + ".dropped." + reason;
  ++counters_[name];
  warn(name, upper(cat) + " record dropped: " + detail);
}

void Bridge::process(std::span<const std::uint8_t> bytes, const TimeReference& ref) {
  scratch_.clear();
  ax::decode(bytes, scratch_);
  for (const ax::BlockInfo& b : scratch_.blocks) {
    std::ostringstream n;
    n << (b.supported ? "block.cat" : "block.unsupported.cat") << std::setw(3) << std::setfill('0')
      << int{b.category};
    ++counters_[n.str()];
  }
  for (const ax::DecodeError& e : scratch_.errors) {
    ++counters_["decode.error"];
    const std::string reason = "decode.error." + (e.category >= 0 ? "cat" + std::to_string(e.category) + "." : "") + e.item;
    ++counters_[reason];
    warn(reason, "decode error: " + e.to_string());
  }
  for (const ax::DecodedRecord& rec : scratch_.records) {
    if (rec.out_of_limits) {
      const std::string cat = category_counter(rec.category);
      ++counters_[cat + ".records"];
      drop(cat.c_str(), "out_of_limits", "a value outside the specification's limits");
      continue;
    }
    if (const auto* r48 = std::get_if<ax::cat048::Record>(&rec.value)) {
      if (auto p = convert(*r48, ref.external)) {
        ++counters_["cat048.published"];
        if (plot_sink_) plot_sink_(*p);
      }
    } else if (const auto* r01 = std::get_if<ax::cat001::Record>(&rec.value)) {
      if (auto p = convert(*r01, ref)) {
        ++counters_["cat001.published"];
        if (plot_sink_) plot_sink_(*p);
      }
    } else if (const auto* r21 = std::get_if<ax::cat021::Record>(&rec.value)) {
      if (auto a = convert(*r21, ref.external)) {
        ++counters_["cat021.published"];
        if (adsb_sink_) adsb_sink_(*a);
      }
    } else if (const auto* r34 = std::get_if<ax::cat034::Record>(&rec.value)) {
      account(*r34, ref.external);
    } else if (const auto* r02 = std::get_if<ax::cat002::Record>(&rec.value)) {
      account(*r02, ref.external);
    } else {
      ++counters_[category_counter(rec.category) + ".records"];  // decoded, not used (CAT062)
    }
  }
}

void Bridge::set_elevation(const Site& s, const TargetReport& t, RadarPlot& p) {
  const std::string cat = t.cat;
  auto from_height = [&](double height_m) {
    return elevation_from_height(s.frame, p.polar.range_m, p.polar.azimuth_deg, height_m + s.radar.geoid_undulation_m);
  };
  if (t.height_3d_ft) {
    if (auto el = from_height(*t.height_3d_ft * ax::kMetresPerFoot)) {
      ++counters_[cat + ".elevation.i110"];
      p.polar.elevation_deg = *el;
      p.elevation_source = ElevationSource::kMeasured;
      return;
    }
    ++counters_[cat + ".elevation.i110_unreachable"];
  }
  if (t.flight_level && !t.flight_level->garbled && !t.flight_level->not_validated) {
    if (auto el = from_height(t.flight_level->pressure_altitude_m())) {
      ++counters_[cat + ".elevation.mode_c"];
      p.polar.elevation_deg = *el;
      p.elevation_source = ElevationSource::kFromModeC;
      return;
    }
    ++counters_[cat + ".elevation.mode_c_unreachable"];
  }
  ++counters_[cat + ".elevation.none"];
  p.polar.elevation_deg = 0.0;
  p.elevation_source = ElevationSource::kNone;
}

template <class ResolveTime>
std::optional<RadarPlot> Bridge::to_plot(const TargetReport& t, ResolveTime resolve_time) {
  const std::string cat = t.cat;
  const std::string shown = upper(cat);
  const std::string item = "I" + cat.substr(3) + "/";
  ++counters_[cat + ".records"];
  if (!t.source) {
    drop(t.cat, "no_data_source", "no " + item + "010 data source");
    return std::nullopt;
  }
  const std::string src = source_name(t.source->sac, t.source->sic);
  const auto it = sites_.find(t.source->key());
  if (it == sites_.end()) {
    // counted per SAC/SIC, and warned about per SAC/SIC (rate-limited)
    ++counters_[cat + ".dropped.unknown_source"];
    const std::string per_source = cat + ".unknown_source." + src;
    ++counters_[per_source];
    warn(per_source, shown + " record dropped: SAC/SIC " + src + " is not in the config");
    return std::nullopt;
  }
  const Site& s = it->second;
  if (t.simulated) {
    drop(t.cat, "simulated", "simulated target report (" + item + "020 SIM) from " + src);
    return std::nullopt;
  }
  if (t.test) {
    drop(t.cat, "test_target", "test target (" + item + "020 TST) from " + src);
    return std::nullopt;
  }
  if (!t.polar) {
    drop(t.cat, "no_position", "no " + item + "040 measured position from " + src);
    return std::nullopt;
  }
  if (!(t.polar->rho_nm > 0.0)) {
    drop(t.cat, "zero_range", item + "040 rho = 0 from " + src);
    return std::nullopt;
  }
  const std::optional<Time> time = resolve_time(src);
  if (!time) return std::nullopt;
  RadarPlot p;
  p.sensor = s.radar.id;
  p.time = *time;
  p.polar.range_m = t.polar->rho_m();
  p.polar.azimuth_deg = wrap_360(t.polar->theta_deg);
  set_elevation(s, t, p);
  if (t.track_number) {
    p.has_track_number = true;
    p.track_number = *t.track_number;
  } else {
    ++counters_[cat + ".no_track_number"];
  }
  if (t.address) {
    p.has_address = true;
    p.address = *t.address & 0xFFFFFFu;
  }
  if (t.mode_3a) {
    if (!t.mode_3a->garbled && !t.mode_3a->not_validated) {
      p.has_mode_3a = true;
      p.mode_3a = t.mode_3a->code;
    } else {
      ++counters_[cat + ".mode_3a.invalid"];
    }
  }
  if (t.flight_level) {
    if (!t.flight_level->garbled && !t.flight_level->not_validated) {
      p.has_mode_c = true;
      p.mode_c_height_m = t.flight_level->pressure_altitude_m();
    } else {
      ++counters_[cat + ".mode_c.invalid"];
    }
  }
  return p;
}

namespace {
/// The items CAT048 and CAT001 target reports have in common, under the same names.
template <class Record>
void common_items(const Record& r, auto& t) {
  t.source = r.data_source;
  t.simulated = r.descriptor && r.descriptor->sim;
  t.test = r.descriptor && r.descriptor->tst;
  t.polar = r.polar;
  t.flight_level = r.flight_level;
  t.mode_3a = r.mode_3a;
}
}  // namespace

std::optional<RadarPlot> Bridge::convert(const ax::cat048::Record& r, std::optional<Time> reference) {
  TargetReport t{"cat048"};
  common_items(r, t);
  t.height_3d_ft = r.height_3d_ft;
  if (r.track_number) t.track_number = *r.track_number;
  t.address = r.aircraft_address;
  return to_plot(t, [&](const std::string& src) -> std::optional<Time> {
    if (!r.time_of_day_s) {
      drop("cat048", "no_time", "no I048/140 time of day from " + src);
      return std::nullopt;
    }
    const auto time = tod_.resolve(*r.time_of_day_s, reference);
    if (!time) drop("cat048", "no_date", "a time of day without a date: give --date or \"date\" in the config");
    return time;
  });
}

std::optional<RadarPlot> Bridge::convert(const ax::cat001::Record& r, const TimeReference& ref) {
  TargetReport t{"cat001"};
  common_items(r, t);
  if (r.descriptor && r.descriptor->track && r.track_plot_number) t.track_number = *r.track_plot_number;
  return to_plot(t, [&](const std::string& src) -> std::optional<Time> {
    if (!r.truncated_time_of_day_s) {
      drop("cat001", "no_time", "no I001/141 truncated time of day from " + src);
      return std::nullopt;
    }
    // The reference: the recording time of the block, else the external time, else the latest
    // time of day resolved (a north marker's, for instance).
    std::optional<Time> reference;
    if (ref.recording_tod_s) reference = tod_.resolve(*ref.recording_tod_s, ref.external);
    if (!reference) reference = ref.external;
    if (!reference) reference = tod_.last();
    if (!reference) {
      drop("cat001", "no_time_reference",
           "an I001/141 truncated time of day with no time to resolve it against (no recording time, receive "
           "time or earlier full time of day)");
      return std::nullopt;
    }
    return ax::resolve_truncated_time_of_day(*r.truncated_time_of_day_s, *reference);
  });
}

std::optional<AdsbReport> Bridge::convert(const ax::cat021::Record& r, std::optional<Time> reference) {
  ++counters_["cat021.records"];
  const std::string src = r.data_source ? source_name(r.data_source->sac, r.data_source->sic) : "?";
  if (r.descriptor && r.descriptor->sim) {
    drop("cat021", "simulated", "simulated target (I021/040 SIM) from " + src);
    return std::nullopt;
  }
  if (r.descriptor && r.descriptor->tst) {
    drop("cat021", "test_target", "test target (I021/040 TST) from " + src);
    return std::nullopt;
  }
  if (!r.target_address) {
    drop("cat021", "no_address", "no I021/080 target address from " + src);
    return std::nullopt;
  }
  const std::optional<double> tod = r.toa_position_s ? r.toa_position_s : r.tomr_position_s;
  if (!tod) {
    drop("cat021", "no_time", "no I021/071 or I021/073 time from " + src);
    return std::nullopt;
  }
  const std::optional<ax::cat021::Position> pos = r.position_hr ? r.position_hr : r.position;
  if (!pos) {
    drop("cat021", "no_position", "no I021/130 or I021/131 position from " + src);
    return std::nullopt;
  }
  if (!r.geometric_height_ft) {
    drop("cat021", "no_geometric_height", "no I021/140 geometric height from " + src);
    return std::nullopt;
  }
  const auto t = tod_.resolve(*tod, reference);
  if (!t) {
    drop("cat021", "no_date", "a time of day without a date: give --date or \"date\" in the config");
    return std::nullopt;
  }
  AdsbReport a;
  a.icao24 = *r.target_address & 0xFFFFFFu;
  a.callsign = r.target_id.value_or("");
  while (!a.callsign.empty() && a.callsign.back() == ' ') a.callsign.pop_back();
  a.time = *t;
  a.position = {pos->lat_deg, pos->lon_deg, *r.geometric_height_ft * ax::kMetresPerFoot};
  if (r.flight_level) a.baro_height_m = *r.flight_level * ax::kFeetPerFlightLevel * ax::kMetresPerFoot;
  if (r.ground_vector) {
    if (!r.ground_vector->range_exceeded) {
      const double gs = r.ground_vector->ground_speed_mps();
      const double tr = r.ground_vector->track_angle_deg * M_PI / 180.0;
      a.vel_east_mps = gs * std::sin(tr);
      a.vel_north_mps = gs * std::cos(tr);
    } else {
      ++counters_["cat021.ground_vector.range_exceeded"];
    }
  }
  const std::optional<ax::cat021::VerticalRate> vr = r.geo_vertical_rate ? r.geo_vertical_rate : r.baro_vertical_rate;
  if (vr) {
    if (!vr->range_exceeded) a.vel_up_mps = vr->mps();
    else ++counters_["cat021.vertical_rate.range_exceeded"];
  }
  if (std::isnan(a.vel_east_mps) || std::isnan(a.vel_up_mps)) ++counters_["cat021.no_velocity"];
  if (r.quality) {
    a.nacp = r.quality->nacp;
    a.nic = r.quality->nucp_nic;
  }
  return a;
}

void Bridge::account_service(const char* cat, const std::optional<ax::DataSourceId>& source, const char* type,
                             std::optional<double> tod_s, std::optional<double> antenna_period_s,
                             std::optional<Time> reference) {
  const std::string c = cat;
  ++counters_[c + ".records"];
  const std::string src = source ? source_name(source->sac, source->sic) : "?";
  const std::optional<Time> t = tod_s ? tod_.resolve(*tod_s, reference) : std::nullopt;
  if (std::string(type) != "north_marker") {
    ++counters_[c + "." + type];
    return;
  }
  ++counters_[c + ".north_marker." + src];
  ScanStats& s = scans_[source ? source->key() : 0xFFFFFFFFu];
  ++s.north_markers;
  if (antenna_period_s) s.antenna_period_s = antenna_period_s;
  if (t) {
    if (!s.first_marker) s.first_marker = t;
    s.last_marker = t;
  }
}

void Bridge::account(const ax::cat034::Record& r, std::optional<Time> reference) {
  const int type = r.message_type ? int{*r.message_type} : -1;
  const char* name = type == ax::cat034::kNorthMarker      ? "north_marker"
                     : type == ax::cat034::kSectorCrossing ? "sector_crossing"
                                                            : "other_message";
  account_service("cat034", r.data_source, name, r.time_of_day_s, r.antenna_period_s, reference);
}

void Bridge::account(const ax::cat002::Record& r, std::optional<Time> reference) {
  const int type = r.message_type ? int{*r.message_type} : -1;
  const char* name = "other_message";
  switch (type) {
    case ax::cat002::kNorthMarker: name = "north_marker"; break;
    case ax::cat002::kSectorCrossing: name = "sector_crossing"; break;
    case ax::cat002::kSouthMarker: name = "south_marker"; break;
    case ax::cat002::kBlindZoneFilteringOn: name = "blind_zone_filtering_on"; break;
    case ax::cat002::kBlindZoneFilteringOff: name = "blind_zone_filtering_off"; break;
    default: break;
  }
  account_service("cat002", r.data_source, name, r.time_of_day_s, r.antenna_period_s, reference);
}

Counters Bridge::counters() const {
  Counters c = counters_;
  c["time.day_changes"] = tod_.day_changes();
  return c;
}

std::uint64_t Bridge::counter(const std::string& name) const {
  const Counters c = counters();
  const auto it = c.find(name);
  return it == c.end() ? 0 : it->second;
}

std::string Bridge::brief() const {
  auto g = [&](const std::string& n) { return counter(n); };
  auto dropped = [&](const std::string& cat) {
    std::uint64_t d = 0;
    for (const auto& [k, v] : counters_)
      if (k.rfind(cat + ".dropped.", 0) == 0) d += v;
    return d;
  };
  std::ostringstream os;
  for (const char* cat : {"cat048", "cat001", "cat021"}) {
    if (std::string(cat) == "cat001" && g("cat001.records") == 0) continue;  // a CAT048-only feed: as before
    os << cat << " " << g(std::string(cat) + ".records") << " in, " << g(std::string(cat) + ".published") << " out, "
       << dropped(cat) << " dropped; ";
  }
  os << "cat034 " << g("cat034.records");
  if (g("cat002.records")) os << "; cat002 " << g("cat002.records");
  os << "; decode errors " << g("decode.error");
  return os.str();
}

std::string Bridge::summary() const {
  std::ostringstream os;
  os << "radreg-asterix: " << brief() << "\n";
  for (const auto& [k, v] : counters()) os << "  " << std::left << std::setw(44) << k << " " << v << "\n";
  for (const auto& [key, s] : scans_) {
    const std::string src = key == 0xFFFFFFFFu ? "?" : source_name(static_cast<std::uint8_t>(key >> 8),
                                                                   static_cast<std::uint8_t>(key & 0xFF));
    os << "  scan " << src << ": " << s.north_markers << " north markers";
    if (s.north_markers > 1 && s.first_marker && s.last_marker)
      os << ", mean interval " << std::fixed << std::setprecision(3)
         << (*s.last_marker - *s.first_marker) / static_cast<double>(s.north_markers - 1) << " s";
    if (s.antenna_period_s) os << ", antenna period (I034/041) " << *s.antenna_period_s << " s";
    os << "\n";
  }
  return os.str();
}

std::string Bridge::counters_json() const {
  nlohmann::json j = nlohmann::json::object();
  nlohmann::json c = nlohmann::json::object();
  for (const auto& [k, v] : counters()) c[k] = v;
  j["counters"] = c;
  nlohmann::json scans = nlohmann::json::object();
  for (const auto& [key, s] : scans_) {
    const std::string src = key == 0xFFFFFFFFu ? "?" : source_name(static_cast<std::uint8_t>(key >> 8),
                                                                   static_cast<std::uint8_t>(key & 0xFF));
    nlohmann::json o;
    o["north_markers"] = s.north_markers;
    if (s.north_markers > 1 && s.first_marker && s.last_marker)
      o["mean_interval_s"] = (*s.last_marker - *s.first_marker) / static_cast<double>(s.north_markers - 1);
    if (s.antenna_period_s) o["antenna_period_s"] = *s.antenna_period_s;
    scans[src] = o;
  }
  j["scans"] = scans;
  return j.dump(2);
}

}  // namespace radreg::bridge
