#include "association/gate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace radreg;

namespace {

const RadarFrame kFrame({47.4820, 8.3970, 866.0});

AdsbPoint point(Icao24 id, double t, Eigen::Vector3d enu, double baro = kNaN) {
  AdsbPoint p;
  p.icao24 = id;
  p.time = t;
  p.enu_m = enu;
  p.height_m = kFrame.enu_to_geodetic(enu).height_m;
  p.baro_height_m = baro;
  return p;
}

}  // namespace

TEST(Gate, RadarHeightFromElevationOrModeC) {
  GateConfig c;
  RadarPlot p;
  p.polar = {100000.0, 45.0, 5.0};
  const Eigen::Vector3d enu = polar_to_enu(p.polar);
  RadarHeight h = radar_height(p, enu, kFrame, c);
  EXPECT_TRUE(h.valid);
  EXPECT_FALSE(h.barometric);
  EXPECT_NEAR(h.height_m, kFrame.polar_to_geodetic(p.polar).height_m, 1e-6);
  // H_lim = 600 m + 100 km x tan(0.75 deg) = 1909 m.
  EXPECT_NEAR(h.limit_m, 600.0 + 100000.0 * std::tan(0.75 * M_PI / 180.0), 1e-6);
  p.has_mode_c = true;
  p.mode_c_height_m = 9144.0;
  h = radar_height(p, enu, kFrame, c);
  EXPECT_TRUE(h.barometric);
  EXPECT_EQ(h.height_m, 9144.0);
  EXPECT_EQ(h.limit_m, 300.0);
  c.height_source = RadarHeightSource::kElevation;
  EXPECT_FALSE(radar_height(p, enu, kFrame, c).barometric);
  c.height_source = RadarHeightSource::kModeC;
  p.has_mode_c = false;
  EXPECT_FALSE(radar_height(p, enu, kFrame, c).valid);  // asked for Mode C, none: no height test
}

TEST(Gate, HeightTestComparesLikeWithLike) {
  const GateConfig c;
  RadarHeight baro{true, true, 10000.0, 300.0};
  AdsbPoint a = point(1, 0.0, {50000, 0, 10400}, 10250.0);
  a.height_m = 10400.0;
  EXPECT_TRUE(height_gate(baro, a, c));  // baro vs baro: 250 m < 300 m
  a.baro_height_m = 10310.0;
  EXPECT_FALSE(height_gate(baro, a, c));  // 310 m
  // No ADS-B baro: compared with the geometric height, limit widened by 300 m + 7 % x 10 km.
  a.baro_height_m = kNaN;
  a.height_m = 10000.0 + 300.0 + 300.0 + 700.0 - 1.0;
  EXPECT_TRUE(height_gate(baro, a, c));
  a.height_m += 2.0;
  EXPECT_FALSE(height_gate(baro, a, c));
  // Geometric radar height vs geometric ADS-B height.
  RadarHeight geo{true, false, 8000.0, 1500.0};
  a.height_m = 9499.0;
  EXPECT_TRUE(height_gate(geo, a, c));
  a.height_m = 6500.0;
  EXPECT_FALSE(height_gate(geo, a, c));
  EXPECT_TRUE(height_gate(RadarHeight{}, a, c));  // no height: no test
  EXPECT_TRUE(time_gate(100.0, 96.01, c));
  EXPECT_FALSE(time_gate(100.0, 96.0, c));  // |dT| < scan period, strictly
  EXPECT_FALSE(time_gate(100.0, 104.0, c));
}

TEST(Gate, GridQueryEqualsBruteForce) {
  GateConfig c;
  c.horizontal_radius_m = 3000.0;
  CoarseGate g(c);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-20000.0, 20000.0), ut(0.0, 30.0), uh(8000.0, 10000.0);
  std::vector<AdsbPoint> all;
  for (int i = 0; i < 3000; ++i) {
    all.push_back(point(static_cast<Icao24>(i % 50), 1000.0 + ut(rng),
                        {50000.0 + u(rng), 30000.0 + u(rng), uh(rng)}));
    g.insert(all.back());
  }
  // Points on and near cell boundaries (cells are 6 km: multiples of 6000 m).
  for (double e : {47999.0, 48000.0, 48001.0}) {
    all.push_back(point(77, 1015.0, {e, 30000.0, 9000.0}));
    g.insert(all.back());
  }
  EXPECT_EQ(g.size(), all.size());
  for (int q = 0; q < 300; ++q) {
    const Eigen::Vector3d enu(50000.0 + u(rng), 30000.0 + u(rng), 9000.0);
    const double t = 1000.0 + ut(rng);
    RadarHeight h{true, false, kFrame.enu_to_geodetic(enu).height_m, 900.0};
    std::vector<AdsbPoint> got;
    g.query(t, enu, h, got);
    std::multiset<std::pair<double, Icao24>> a, b;
    for (const auto& p : got) a.insert({p.time, p.icao24});
    for (const auto& p : all) {
      if (time_gate(t, p.time, c) && (p.enu_m.head<2>() - enu.head<2>()).norm() < 3000.0 &&
          height_gate(h, p, c)) {
        b.insert({p.time, p.icao24});
      }
    }
    EXPECT_EQ(a, b) << "query " << q;
  }
  // A plot at the boundary sees the points on both sides.
  std::vector<AdsbPoint> got;
  g.query(1015.0, {48000.0, 30000.0, 9000.0}, RadarHeight{}, got);
  EXPECT_GE(std::count_if(got.begin(), got.end(), [](const AdsbPoint& p) { return p.icao24 == 77; }), 3);
  // Expiry is in insertion order (a memory bound, the time gate does the filtering): with the
  // random-time insertions above, everything goes once the cutoff passes the newest point.
  g.expire(1e9);
  EXPECT_EQ(g.size(), 0u);
  // In time order (as ADS-B arrives), expiry drops exactly the points older than the cutoff,
  // and the freed slots are reused.
  std::sort(all.begin(), all.end(), [](const AdsbPoint& a, const AdsbPoint& b) { return a.time < b.time; });
  for (const auto& p : all) g.insert(p);
  g.expire(1015.0);
  const auto older = static_cast<std::size_t>(std::count_if(
      all.begin(), all.end(), [](const AdsbPoint& p) { return p.time < 1015.0; }));
  EXPECT_EQ(g.size(), all.size() - older);
  for (int q = 0; q < 50; ++q) {
    std::vector<AdsbPoint> r;
    g.query(1012.0, {50000.0 + u(rng), 30000.0 + u(rng), 9000.0}, RadarHeight{}, r);
    for (const auto& p : r) EXPECT_GE(p.time, 1015.0);
  }
}
