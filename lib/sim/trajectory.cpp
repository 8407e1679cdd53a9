#include "sim/trajectory.hpp"

#include <algorithm>
#include <charconv>
#include <map>
#include <stdexcept>
#include <tuple>

namespace radreg {
namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      out.push_back(line.substr(start));
      return out;
    }
    out.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

bool to_double(std::string_view s, double& v) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

std::vector<Flight> parse_trajectory_csv(std::string_view csv, Time t0, Time t1, double max_gap_s,
                                         TrajectoryParseStats* stats) {
  TrajectoryParseStats st;
  std::size_t pos = 0;
  auto next_line = [&](std::string_view& line) {
    if (pos >= csv.size()) return false;
    std::size_t nl = csv.find('\n', pos);
    if (nl == std::string_view::npos) nl = csv.size();
    line = csv.substr(pos, nl - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = nl + 1;
    return true;
  };
  std::string_view header;
  if (!next_line(header)) throw std::runtime_error("trajectory file is empty");
  const auto names = split(header);
  auto col = [&](std::string_view name) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw std::runtime_error("trajectory file has no column '" + std::string(name) + "'");
    return static_cast<std::size_t>(it - names.begin());
  };
  const std::size_t c_time = col("time_unix_s"), c_icao = col("icao24"), c_cs = col("callsign"),
                    c_lat = col("latitude_deg"), c_lon = col("longitude_deg"),
                    c_alt = col("baro_altitude_ft");
  const std::size_t ncols = names.size();

  using Key = std::tuple<Icao24, std::string>;
  std::map<Key, std::vector<TrajectoryPoint>> by_key;
  std::string_view line;
  while (next_line(line)) {
    if (line.empty()) continue;
    ++st.rows;
    const auto f = split(line);
    double t = 0, lat = 0, lon = 0, alt = 0;
    if (f.size() < ncols || !to_double(f[c_time], t)) {
      ++st.malformed;
      continue;
    }
    if (t < t0 || t > t1) continue;
    unsigned icao = 0;
    const auto ic = f[c_icao];
    if (ic.empty() || std::from_chars(ic.data(), ic.data() + ic.size(), icao, 16).ec != std::errc() ||
        icao > 0xFFFFFFu) {
      ++st.malformed;
      continue;
    }
    if (!to_double(f[c_lat], lat) || !to_double(f[c_lon], lon) || !to_double(f[c_alt], alt)) {
      ++st.incomplete;
      continue;
    }
    ++st.used;
    TrajectoryPoint p;
    p.time = t;
    p.position = {lat, lon, alt * 0.3048};
    p.baro_altitude_m = alt * 0.3048;
    by_key[Key{icao, std::string(f[c_cs])}].push_back(p);
  }

  std::vector<Flight> flights;
  for (auto& [key, pts] : by_key) {
    std::stable_sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
    Flight cur;
    cur.icao24 = std::get<0>(key);
    cur.callsign = std::get<1>(key);
    for (const auto& p : pts) {
      if (!cur.points.empty() && p.time <= cur.points.back().time) continue;  // duplicate time
      if (!cur.points.empty() && p.time - cur.points.back().time > max_gap_s) {
        flights.push_back(cur);
        cur.points.clear();
      }
      cur.points.push_back(p);
    }
    if (!cur.points.empty()) flights.push_back(std::move(cur));
  }
  if (stats) *stats = st;
  return flights;
}

}  // namespace radreg
