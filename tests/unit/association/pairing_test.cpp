#include "association/pairing.hpp"

#include <gtest/gtest.h>

#include <map>

#include "scene.hpp"

using namespace radreg;
using namespace radreg::testing;

TEST(AssociationTimeline, IntervalsAreHalfOpen) {
  using K = AssociationEventKind;
  AssociationTimeline tl;
  tl.apply({K::kStarted, AssociationEndReason::kNone, 7, 0xa, 10.0});
  tl.apply({K::kEnded, AssociationEndReason::kOtherFlightWins, 7, 0xa, 50.0});
  tl.apply({K::kStarted, AssociationEndReason::kNone, 7, 0xb, 50.0});
  EXPECT_FALSE(tl.flight_at(7, 9.99));
  EXPECT_EQ(tl.flight_at(7, 10.0), 0xau);
  EXPECT_EQ(tl.flight_at(7, 49.99), 0xau);
  EXPECT_EQ(tl.flight_at(7, 50.0), 0xbu);
  EXPECT_EQ(tl.flight_at(7, 1e12), 0xbu);
  EXPECT_FALSE(tl.flight_at(8, 20.0));
  ASSERT_EQ(tl.intervals(7).size(), 2u);
  EXPECT_EQ(tl.intervals(7)[0].end, 50.0);
  EXPECT_EQ(tl.tracks(), std::vector<TrackNumber>{7});
}

TEST(MatchedPairs, WindowProductAgreesWithTheLiveOne) {
  using V = Eigen::Vector3d;
  std::vector<SceneTarget> t{{1, 0xd00001, straight(V(-80e3, 40e3, 9000), V(220, 0, 0))},
                             {2, 0xd00002, turning(V(30e3, -60e3, 7000), 0.0, 200.0, 0.0, 200.0, 320.0, 1.5)},
                             {3, std::nullopt, straight(V(60e3, 60e3, 5000), V(-150, 0, 0))}};
  SceneConfig c;
  c.duration_s = 900.0;
  const Scene sc = make_scene(t, c);
  const RadarFrame frame(c.site);
  const auto run = associate_recording(frame, {}, sc.plots, sc.adsb);
  AssociationTimeline tl;
  tl.apply(run.events);
  AdsbHistoryConfig keep_all;
  keep_all.retention_s = 0.0;
  AdsbHistory h(frame, keep_all);
  for (const auto& r : sc.adsb) h.add(r);
  const auto pairs = matched_pairs(sc.plots, tl, h, c.t0 + 100.0, c.t0 + 800.0);
  ASSERT_FALSE(pairs.empty());
  std::map<std::pair<TrackNumber, double>, const MatchedPair*> by_key;
  for (const auto& m : pairs) {
    EXPECT_GE(m.time, c.t0 + 100.0);
    EXPECT_LE(m.time, c.t0 + 800.0);
    EXPECT_NE(m.track_number, 3u);  // the non-cooperative target
    by_key[{m.track_number, m.time}] = &m;
  }
  // Every live pair inside the window is in the window product, with the same ADS-B position to
  // within a decimetre (the live sync sees only the knots up to T + 5 s, the window one all).
  std::size_t found = 0;
  for (const auto& m : run.pairs) {
    if (m.time < c.t0 + 100.0 || m.time > c.t0 + 800.0) continue;
    auto it = by_key.find({m.track_number, m.time});
    ASSERT_NE(it, by_key.end());
    EXPECT_EQ(it->second->icao24, m.icao24);
    EXPECT_LT((it->second->adsb_enu_m - m.adsb_enu_m).norm(), 0.1);
    EXPECT_LT((it->second->adsb_vel_enu_mps - m.adsb_vel_enu_mps).norm(), 0.1);
    EXPECT_EQ(it->second->radar.range_m, m.radar.range_m);
    ++found;
  }
  EXPECT_GT(found, 300u);
  EXPECT_GE(pairs.size(), found);
}
