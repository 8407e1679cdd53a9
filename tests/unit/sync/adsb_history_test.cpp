#include "sync/adsb_history.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace radreg;

namespace {

const Geodetic kSite{47.4820, 8.3970, 866.0};
constexpr double kT0 = 1533117600.0;

// A flight turning at 1.5 deg/s, 230 m/s, 40 km north-east of the site at 9 km.
Eigen::Vector3d turning_enu(double t) {
  const double w = 1.5 * M_PI / 180.0, r = 230.0 / w, s = t - kT0;
  return {30000.0 + r * std::cos(w * s), 25000.0 + r * std::sin(w * s), 9000.0 + 2.0 * s};
}
Eigen::Vector3d turning_vel(double t) {
  const double w = 1.5 * M_PI / 180.0, r = 230.0 / w, s = t - kT0;
  return {-r * w * std::sin(w * s), r * w * std::cos(w * s), 2.0};
}

AdsbReport report(const RadarFrame& f, Icao24 id, double t) {
  AdsbReport r;
  r.icao24 = id;
  r.time = t;
  r.position = f.enu_to_geodetic(turning_enu(t));
  r.baro_height_m = r.position.height_m - 50.0;
  return r;
}

}  // namespace

TEST(AdsbHistory, SyncsATurningFlightAtRadarTimes) {
  const RadarFrame frame(kSite);
  AdsbHistory h(frame);
  for (int k = 0; k <= 120; ++k) h.add(report(frame, 0xabc123, kT0 + k));
  EXPECT_EQ(h.flight_count(), 1u);
  EXPECT_EQ(h.point_count(), 121u);
  double worst_p = 0, worst_v = 0;
  for (double t = kT0 + 0.3; t < kT0 + 120.0; t += 4.0) {  // radar every 4 s
    const auto s = h.sync(0xabc123, t);
    ASSERT_TRUE(s.has_value());
    worst_p = std::max(worst_p, (s->position_m - turning_enu(t)).norm());
    worst_v = std::max(worst_v, (s->velocity_mps - turning_vel(t)).norm());
  }
  // 1 s knots on a 1.5 deg/s turn: spline error (5/384) h^4 R w^4 ~ 5e-5 m; the geodetic round
  // trip is exact to well under a millimetre.
  EXPECT_LT(worst_p, 1e-3);
  EXPECT_LT(worst_v, 1e-3);
  EXPECT_FALSE(h.sync(0xabc123, kT0 - 0.5));   // no extrapolation
  EXPECT_FALSE(h.sync(0xabc123, kT0 + 120.5));
  EXPECT_FALSE(h.sync(0x000001, kT0 + 10.0));  // unknown flight
}

TEST(AdsbHistory, StoresConvertedPointsAndHandlesLateReports) {
  const RadarFrame frame(kSite);
  AdsbHistory h(frame);
  for (int k : {0, 1, 2, 4, 5, 3, 6}) h.add(report(frame, 7, kT0 + k));  // 3 arrives late
  const auto pts = h.points(7);
  ASSERT_EQ(pts.size(), 7u);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(pts[i].time, kT0 + static_cast<double>(i));
    EXPECT_LT((pts[i].enu_m - turning_enu(pts[i].time)).norm(), 1e-6);
    EXPECT_NEAR(pts[i].baro_height_m, pts[i].height_m - 50.0, 1e-9);
  }
  EXPECT_EQ(h.points(7, kT0 + 1.5, kT0 + 4.0).size(), 3u);
  AdsbReport bad = report(frame, 7, kT0 + 7);
  bad.position.lat_deg = std::nan("");
  EXPECT_FALSE(h.add(bad));
  EXPECT_EQ(h.points(7).size(), 7u);
}

TEST(AdsbHistory, MemoryIsBoundedByRetention) {
  const RadarFrame frame(kSite);
  AdsbHistoryConfig cfg;
  cfg.retention_s = 60.0;
  AdsbHistory h(frame, cfg);
  // Flight 1 reports for 10 minutes; flight 2 stops after 30 s and must be forgotten.
  for (int k = 0; k < 600; ++k) {
    h.add(report(frame, 1, kT0 + k));
    if (k < 30) h.add(report(frame, 2, kT0 + k));
    EXPECT_LE(h.points(1).size(), 61u);
  }
  EXPECT_EQ(h.flights(), std::vector<Icao24>{1});
  EXPECT_GE(h.points(1).front().time, kT0 + 599 - 60.0);
  EXPECT_TRUE(h.sync(1, kT0 + 580.5));
  EXPECT_FALSE(h.sync(1, kT0 + 500.0));  // pruned
  h.prune(kT0 + 1e6);
  EXPECT_EQ(h.flight_count(), 0u);
}
