// Helpers of the simulator tests: the bundled scenarios (simulated once per test program),
// scenario variants written to temporary files, and a bit-for-bit comparison of two outputs.
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "geo/frames.hpp"
#include "io/json_reader.hpp"
#include "io/scenario_file.hpp"
#include "sim/simulator.hpp"

namespace radreg::test {

inline std::string scenario_path(const std::string& name) {
  return std::string(RADREG_TEST_DATA) + "/scenarios/" + name + ".json";
}

/// A bundled scenario and its simulation, computed once per program.
struct SimRun {
  Scenario scenario;
  SimOutput sim;
};
inline const SimRun& bundled(const std::string& name) {
  static std::map<std::string, SimRun> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    SimRun r;
    r.scenario = load_scenario(scenario_path(name));
    r.sim = simulate_file(r.scenario);
    it = cache.emplace(name, std::move(r)).first;
  }
  return it->second;
}

inline nlohmann::json scenario_json(const std::string& name) {
  std::ifstream in(scenario_path(name));
  nlohmann::json j = nlohmann::json::parse(in);
  // make traffic.source absolute, so the variant can live anywhere
  j["traffic"]["source"] = std::string(RADREG_TEST_DATA) + "/scenarios/" + j["traffic"]["source"].get<std::string>();
  return j;
}

/// Writes `j` to a temporary file and returns its path.
inline std::string write_scenario(const nlohmann::json& j, const std::string& file = "variant.json") {
  const std::string path = ::testing::TempDir() + file;
  std::ofstream(path) << j.dump(1);
  return path;
}

/// The message of the ConfigError that loading `j` throws ("" if it loads).
inline std::string rejection(const nlohmann::json& j) {
  try {
    load_scenario(write_scenario(j, "rejected.json"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

/// Displacement (m) of `p` from `at` in the local east-north-up frame at `at`.
inline Vec3 local_offset(const Geodetic& at, const Geodetic& p) { return RadarFrame(at).geodetic_to_enu(p); }

/// Prints a measured figure into the test log ("[ measured ] what: value").
template <typename... T>
void note(const T&... parts) {
  std::ostringstream os;
  (os << ... << parts);
  std::cout << "[ measured ] " << os.str() << std::endl;
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Every sample and every truth of two simulations, compared bit for bit (gtest failures).
inline void expect_identical(const SimOutput& a, const SimOutput& b) {
  ASSERT_EQ(a.flights.size(), b.flights.size());
  for (std::size_t i = 0; i < a.flights.size(); ++i) {
    EXPECT_EQ(a.flights[i].icao24, b.flights[i].icao24);
    EXPECT_EQ(a.flights[i].cooperative, b.flights[i].cooperative);
    EXPECT_EQ(a.flights[i].ghost, b.flights[i].ghost);
    EXPECT_EQ(a.flights[i].fault, b.flights[i].fault);
    EXPECT_TRUE(same_bits(a.flights[i].time_in_coverage_s, b.flights[i].time_in_coverage_s));
    const auto &sa = a.paths[i].spline(), &sb = b.paths[i].spline();
    ASSERT_EQ(sa.t.size(), sb.t.size());
    for (std::size_t k = 0; k < sa.t.size(); ++k)
      for (int x = 0; x < 3; ++x) {
        ASSERT_TRUE(same_bits(sa.value[k][x], sb.value[k][x])) << "flight " << i << " knot " << k;
        ASSERT_TRUE(same_bits(sa.second[k][x], sb.second[k][x])) << "flight " << i << " knot " << k;
      }
  }
  ASSERT_EQ(a.radars.size(), b.radars.size());
  for (std::size_t r = 0; r < a.radars.size(); ++r) {
    const auto &pa = a.radars[r].plots, &pb = b.radars[r].plots;
    ASSERT_EQ(pa.size(), pb.size()) << "radar " << r;
    for (std::size_t i = 0; i < pa.size(); ++i) {
      const RadarPlot &p = pa[i].plot, &q = pb[i].plot;
      ASSERT_TRUE(same_bits(p.time, q.time) && same_bits(p.polar.range_m, q.polar.range_m) &&
                  same_bits(p.polar.azimuth_deg, q.polar.azimuth_deg) &&
                  same_bits(p.polar.elevation_deg, q.polar.elevation_deg))
          << "radar " << r << " plot " << i;
      ASSERT_EQ(p.has_track_number, q.has_track_number);
      ASSERT_EQ(p.track_number, q.track_number);
      ASSERT_EQ(p.has_address, q.has_address);
      ASSERT_EQ(p.address, q.address);
      ASSERT_EQ(p.has_mode_c, q.has_mode_c);
      ASSERT_TRUE(p.has_mode_c ? same_bits(p.mode_c_height_m, q.mode_c_height_m) : true);
      ASSERT_EQ(p.elevation_source, q.elevation_source);
      ASSERT_EQ(pa[i].flight, pb[i].flight);
      ASSERT_EQ(pa[i].false_alarm, pb[i].false_alarm);
    }
  }
  ASSERT_EQ(a.adsb.size(), b.adsb.size());
  for (std::size_t i = 0; i < a.adsb.size(); ++i) {
    const AdsbReport &p = a.adsb[i].report, &q = b.adsb[i].report;
    ASSERT_EQ(p.icao24, q.icao24) << i;
    ASSERT_TRUE(same_bits(p.time, q.time) && same_bits(p.position.lat_deg, q.position.lat_deg) &&
                same_bits(p.position.lon_deg, q.position.lon_deg) && same_bits(p.position.height_m, q.position.height_m) &&
                same_bits(p.baro_height_m, q.baro_height_m) && same_bits(p.vel_east_mps, q.vel_east_mps) &&
                same_bits(p.vel_north_mps, q.vel_north_mps) && same_bits(p.vel_up_mps, q.vel_up_mps))
        << "ADS-B report " << i;
    ASSERT_EQ(p.nacp, q.nacp);
  }
}

}  // namespace radreg::test
