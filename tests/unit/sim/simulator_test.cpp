#include "sim/simulator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>

#include "io/json_reader.hpp"
#include "io/scenario_file.hpp"
#include "geo/correction.hpp"

using namespace radreg;

namespace {
std::string scenario_path(const std::string& name) {
  return std::string(RADREG_TEST_DATA) + "/scenarios/" + name + ".json";
}

const SimOutput& s2() {
  static const SimOutput out = simulate_file(load_scenario(scenario_path("paper-s2")));
  return out;
}
}  // namespace

TEST(Scenario, LoadsTheBundledScenarios) {
  const Scenario s = load_scenario(scenario_path("paper-s2"));
  EXPECT_EQ(s.name, "paper-s2");
  EXPECT_EQ(s.seed, 2u);
  ASSERT_EQ(s.radars.size(), 1u);
  EXPECT_DOUBLE_EQ(s.radars[0].scan_period_s, 4.0);
  ASSERT_TRUE(s.radars[0].cartesian.has_value());
  EXPECT_FALSE(s.radars[0].polar.has_value());
  EXPECT_DOUBLE_EQ(s.radars[0].cartesian->noise_sigma_m[1], 100.0);
  const Scenario p = load_scenario(scenario_path("primary-polar"));
  ASSERT_TRUE(p.radars[0].polar.has_value());
  EXPECT_DOUBLE_EQ(p.radars[0].polar->range_gain, 1.0003);
  EXPECT_DOUBLE_EQ(p.traffic.non_cooperative_share, 0.15);
}

namespace {
std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
std::string rejection(const std::string& text) {
  try {
    load_scenario(write_temp("bad_scenario.json", text));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
std::string base_scenario() {
  std::ifstream in(scenario_path("paper-s1"));
  return std::string(std::istreambuf_iterator<char>(in), {});
}
std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}
}  // namespace

TEST(Scenario, RejectsUnknownKeysAndBadValuesNamingTheKey) {
  const std::string base = base_scenario();
  EXPECT_EQ(rejection(base), "");
  std::string e = rejection(replace(base, "\"seed\": 1,", "\"seed\": 1, \"sede\": 2,"));
  EXPECT_NE(e.find("'sede'"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  e = rejection(replace(base, "\"scan_period_s\": 4.0", "\"scan_period_s\": -4.0"));
  EXPECT_NE(e.find("radar.scan_period_s"), std::string::npos) << e;
  EXPECT_NE(e.find("bad_scenario.json"), std::string::npos) << e;
  e = rejection(replace(base, "\"lat_deg\": 47.4820,", ""));
  EXPECT_NE(e.find("radar.site.lat_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
  e = rejection(replace(base, "\"offset_m\": [200.0, 200.0, 400.0]", "\"offset_m\": [200.0, 200.0]"));
  EXPECT_NE(e.find("radar_error.cartesian.offset_m"), std::string::npos) << e;
  e = rejection(replace(base, "\"max_tracks\": 90", "\"max_tracks\": \"ninety\""));
  EXPECT_NE(e.find("traffic.max_tracks"), std::string::npos) << e;
}

TEST(Simulator, SameSeedGivesIdenticalSamples) {
  const Scenario sc = load_scenario(scenario_path("paper-s2"));
  const SimOutput a = simulate_file(sc);
  const SimOutput& b = s2();
  const auto& ap = a.radars[0].plots;
  const auto& bp = b.radars[0].plots;
  ASSERT_EQ(ap.size(), bp.size());
  ASSERT_EQ(a.adsb.size(), b.adsb.size());
  for (std::size_t i = 0; i < ap.size(); ++i) {
    const auto &p = ap[i].plot, &q = bp[i].plot;
    ASSERT_EQ(std::memcmp(&p.polar, &q.polar, sizeof p.polar), 0) << i;
    ASSERT_EQ(p.time, q.time);
    ASSERT_EQ(p.track_number, q.track_number);
  }
  for (std::size_t i = 0; i < a.adsb.size(); ++i) {
    ASSERT_EQ(a.adsb[i].report.position.lat_deg, b.adsb[i].report.position.lat_deg);
    ASSERT_EQ(a.adsb[i].report.position.height_m, b.adsb[i].report.position.height_m);
  }
  // a different seed gives different noise
  Scenario other = sc;
  other.seed = 99;
  const SimOutput c = simulate_file(other);
  ASSERT_FALSE(c.radars[0].plots.empty());
  EXPECT_NE(c.radars[0].plots[0].plot.polar.range_m, ap[0].plot.polar.range_m);
}

TEST(Simulator, PaperS2HasTheScenarioShape) {
  const SimOutput& o = s2();
  EXPECT_EQ(o.flights.size(), 90u);
  for (const auto& f : o.flights) EXPECT_TRUE(f.cooperative);
  // one track number per flight, and one flight per track number
  std::map<std::size_t, std::set<TrackNumber>> numbers_of_flight;
  std::map<TrackNumber, std::set<std::size_t>> flights_of_number;
  for (const auto& p : o.radars[0].plots) {
    ASSERT_TRUE(p.plot.has_track_number);
    numbers_of_flight[p.flight].insert(p.plot.track_number);
    flights_of_number[p.plot.track_number].insert(p.flight);
  }
  EXPECT_EQ(numbers_of_flight.size(), 90u);
  EXPECT_EQ(flights_of_number.size(), 90u);
  for (const auto& [f, n] : numbers_of_flight) EXPECT_EQ(n.size(), 1u);
  // plots of each track are one scan apart (detection probability 1), at the beam time
  std::map<TrackNumber, std::vector<const SimPlot*>> by_track;
  for (const auto& p : o.radars[0].plots) by_track[p.plot.track_number].push_back(&p);
  int gaps_ok = 0, gaps = 0;
  for (const auto& [tn, v] : by_track)
    for (std::size_t i = 1; i < v.size(); ++i) {
      const double dt = v[i]->true_time - v[i - 1]->true_time;
      ++gaps;
      if (std::abs(dt - 4.0) < 0.2) ++gaps_ok;
      const double beam = std::fmod(v[i]->true_time - 1533117600.0, 4.0) / 4.0 * 360.0;
      ASSERT_NEAR(wrap_180(beam - v[i]->true_polar.azimuth_deg), 0.0, 0.01);
    }
  EXPECT_GT(gaps_ok, 0.99 * gaps);
  // one plot per scan while in coverage, and ADS-B every second over each flight's span
  double coverage = 0;
  for (const auto& f : o.flights) coverage += f.time_in_coverage_s;
  EXPECT_NEAR(static_cast<double>(o.radars[0].plots.size()), coverage / 4.0, 0.03 * coverage / 4.0);
  EXPECT_GE(static_cast<double>(o.adsb.size()), coverage * 0.98);
}

TEST(Simulator, CartesianErrorStatisticsMatchTheScenario) {
  const SimOutput& o = s2();
  const Bias bias = o.radars[0].bias.at(1533117600.0);
  ASSERT_EQ(bias.model, BiasModel::kRigid);
  ASSERT_TRUE(o.radars[0].bias.constant());
  const Mat3 R = bias.rigid.rotation;
  const double angle = Eigen::AngleAxisd(R).angle() * 180.0 / M_PI;
  EXPECT_GE(angle, 0.2 - 1e-9);
  EXPECT_LE(angle, 0.3 + 1e-9);
  Vec3 sum = Vec3::Zero(), sq = Vec3::Zero();
  for (const auto& p : o.radars[0].plots) {
    const Vec3 e = polar_to_enu(p.plot.polar) - (R * p.true_enu + bias.rigid.translation_m);
    sum += e;
    sq += e.cwiseProduct(e);
  }
  const double n = static_cast<double>(o.radars[0].plots.size());
  const Vec3 mean = sum / n, sd = (sq / n - mean.cwiseProduct(mean)).cwiseSqrt();
  EXPECT_NEAR(mean.x(), 0.0, 2.0);
  EXPECT_NEAR(sd.x(), 50.0, 1.0);
  EXPECT_NEAR(sd.y(), 100.0, 2.0);
  EXPECT_NEAR(sd.z(), 100.0, 2.0);
}

TEST(Simulator, PolarErrorAndNonCooperativeShare) {
  const SimOutput o = simulate_file(load_scenario(scenario_path("primary-polar")));
  // max_tracks is 120 but only 99 flights of the file come into this radar's coverage that hour
  EXPECT_EQ(o.flights.size(), 99u);
  int noncoop = 0;
  std::set<Icao24> with_adsb;
  for (const auto& a : o.adsb) with_adsb.insert(a.report.icao24);
  for (const auto& f : o.flights) {
    if (!f.cooperative) {
      ++noncoop;
      EXPECT_EQ(with_adsb.count(f.icao24), 0u);
    }
  }
  EXPECT_EQ(noncoop, 15);  // round(0.15 × 99)
  const Bias bias = o.radars[0].bias.base();
  ASSERT_EQ(bias.model, BiasModel::kPolar);
  double sr = 0, sa = 0, se = 0, sa2 = 0;
  for (const auto& p : o.radars[0].plots) {
    const Corrected c = correct(bias, p.plot.time, p.plot.polar);
    sr += c.polar.range_m - p.true_polar.range_m;
    const double da = wrap_180(c.polar.azimuth_deg - p.true_polar.azimuth_deg);
    sa += da;
    sa2 += da * da;
    se += c.polar.elevation_deg - p.true_polar.elevation_deg;
  }
  const double n = static_cast<double>(o.radars[0].plots.size());
  EXPECT_NEAR(sr / n, 0.0, 1.0);
  EXPECT_NEAR(sa / n, 0.0, 0.003);
  EXPECT_NEAR(se / n, 0.0, 0.004);
  EXPECT_NEAR(std::sqrt(sa2 / n), 0.10, 0.005);
  // detection probability 0.95: about 5 % of scans miss
  EXPECT_LT(n, 0.97 * 99 * 600);
}

TEST(Simulator, AdsbErrorIsAsSpecified) {
  const SimOutput& o = s2();
  // rebuild the truth paths and compare heights: vertical error sigma 8 m
  double s = 0, s2sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < o.adsb.size(); i += 37) {
    const auto& a = o.adsb[i];
    const double dh = a.report.position.height_m - a.report.baro_height_m;
    s += dh;
    s2sum += dh * dh;
    ++n;
  }
  EXPECT_NEAR(s / static_cast<double>(n), 0.0, 0.5);
  EXPECT_NEAR(std::sqrt(s2sum / static_cast<double>(n)), 8.0, 0.4);
}
