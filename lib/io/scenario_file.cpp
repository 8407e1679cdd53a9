#include "io/scenario_file.hpp"

#include <zlib.h>

#include <filesystem>
#include <stdexcept>

#include "io/json_reader.hpp"

namespace radreg {

Scenario load_scenario(const std::string& path) {
  const nlohmann::json doc = read_json_file(path);
  JsonObject root(doc, path, "");
  Scenario s;
  s.name = root.string("name");
  s.description = root.string("description");
  s.seed = static_cast<std::uint64_t>(root.integer("seed", 0, std::numeric_limits<long long>::max()));
  {
    JsonObject r = root.object("radar");
    s.radar.id = static_cast<SensorId>(r.integer("id", 0, 0xFFFFFFFFLL));
    JsonObject site = r.object("site");
    s.radar.site.lat_deg = site.number("lat_deg", -90, 90);
    s.radar.site.lon_deg = site.number("lon_deg", -180, 180);
    s.radar.site.height_m = site.number("height_m", -500, 9000);
    site.finish();
    s.radar.scan_period_s = r.number("scan_period_s", 0.1, 60);
    s.radar.max_range_m = r.number("max_range_m", 1000, 1e6);
    s.radar.detection_probability = r.number_or("detection_probability", 1.0, 0.0, 1.0);
    r.finish();
  }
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
    t.finish();
  }
  {
    JsonObject a = root.object("adsb_error");
    s.adsb_error.horizontal_sigma_m = a.number("horizontal_sigma_m", 0, 1e4);
    s.adsb_error.vertical_sigma_m = a.number("vertical_sigma_m", 0, 1e4);
    a.finish();
  }
  {
    JsonObject e = root.object("radar_error");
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
      s.cartesian = ce;
    } else {
      JsonObject p = e.object("polar");
      PolarError pe;
      pe.range_offset_m = p.number("range_offset_m", -1e5, 1e5);
      pe.range_gain = p.number("range_gain", 0.5, 2.0);
      pe.azimuth_offset_deg = p.number("azimuth_offset_deg", -180, 180);
      pe.elevation_offset_deg = p.number("elevation_offset_deg", -90, 90);
      pe.time_offset_s = p.number("time_offset_s", -3600, 3600);
      pe.range_sigma_m = p.number("range_sigma_m", 0, 1e5);
      pe.azimuth_sigma_deg = p.number("azimuth_sigma_deg", 0, 90);
      pe.elevation_sigma_deg = p.number("elevation_sigma_deg", 0, 90);
      p.finish();
      s.polar = pe;
    }
    e.finish();
  }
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
