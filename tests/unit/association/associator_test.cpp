#include "association/associator.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "association/pairing.hpp"
#include "scene.hpp"

using namespace radreg;
using namespace radreg::testing;

namespace {

constexpr Icao24 kA = 0xa00001, kB = 0xa00002, kC = 0xa00003, kD = 0xa00004, kE = 0xa00005,
                 kF = 0xa00006, kG = 0xa00007, kH = 0xa00008, kI = 0xa00009, kJ = 0xa0000a,
                 kK = 0xa0000b, kL = 0xa0000c, kM = 0xa0000d, kN = 0xa0000e;

// 14 cooperative flights and 4 non-cooperative targets over 30 minutes, 200 km around the radar.
std::vector<SceneTarget> multi_flight_targets() {
  using V = Eigen::Vector3d;
  return {
      // A east-bound and B north-bound at the same height cross exactly (both at (50, 50) km at
      // s = 1087 s); J (south-bound) crosses A's path at the same moment as A, 3 km lower.
      {1, kA, straight(V(-200e3, 50e3, 9000), V(230, 0, 0))},
      {2, kB, straight(V(50e3, -200e3, 9000), V(0, 230, 0))},
      {10, kJ, straight(V(-50e3, 200e3, 6000), V(0, -230, 0))},
      {3, kC, straight(V(200e3, -30e3, 10500), V(-220, 0, 0))},
      {4, kD, straight(V(-150e3, -150e3, 10500), V(150, 150, 0))},
      // E turns through 180 deg at 1.5 deg/s; F climbs; M circles all the time.
      {5, kE, turning(V(-100e3, 120e3, 7000), 90.0, 200.0, 0.0, 600.0, 720.0, 1.5)},
      {6, kF, turning(V(0, -20e3, 3000), 0.0, 120.0, 4.0, 1e9, 1e9, 0.0)},
      {13, kM, turning(V(0, 100e3, 4000), 270.0, 150.0, 0.0, 0.0, 1e9, 0.5)},
      // G and H fly in parallel 3 km apart at the same height: two flights in every gate.
      {7, kG, straight(V(-200e3, -80e3, 8000), V(225, 0, 0))},
      {8, kH, straight(V(-200e3, -77e3, 8000), V(225, 0, 0))},
      {9, kI, straight(V(120e3, 150e3, 11000), V(-160, -160, 0))},
      // K and L head-on at the same height, passing 2 km apart at s = 900 s.
      {11, kK, straight(V(-180e3, -120e3, 9500), V(200, 0, 0))},
      {12, kL, straight(V(180e3, -118e3, 9500), V(-200, 0, 0))},
      {14, kN, straight(V(100e3, 0, 5000), V(0, 120, 0))},
      // Non-cooperative: X1 crosses G's path just as G gets there (s = 622 s), same height;
      // X2 shadows C 6 km to the side; X3 is alone; X4 flies 3.5 km beside N, 400 m higher.
      {101, std::nullopt, straight(V(-60e3, -80e3 - 220.0 * 622.0, 8000), V(0, 220, 0))},
      {102, std::nullopt, straight(V(200e3, -36e3, 10500), V(-220, 0, 0))},
      {103, std::nullopt, straight(V(80e3, -100e3, 2000), V(-100, 50, 0))},
      {104, std::nullopt, straight(V(103.5e3, 0, 5400), V(0, 120, 0))},
  };
}

struct Score {
  std::size_t associated = 0, correct = 0, coop_plots = 0, noncoop_associated = 0;
  double precision() const { return associated ? double(correct) / double(associated) : 1.0; }
  double recall() const { return coop_plots ? double(correct) / double(coop_plots) : 1.0; }
};

Score score(const Scene& sc, const AssociationTimeline& tl) {
  Score s;
  for (const auto& p : sc.plots) {
    const auto truth = sc.plot_truth.at({p.track_number, p.time});
    const auto got = tl.flight_at(p.track_number, p.time);
    if (truth) ++s.coop_plots;
    if (got) {
      ++s.associated;
      if (got == truth) ++s.correct;
      if (!sc.truth.at(p.track_number)) ++s.noncoop_associated;
    }
  }
  return s;
}

// Drives an Associator live, scan by scan: each scan's plots arrive with the ADS-B up to the
// end of that scan.
RecordingAssociation run_live(const Scene& sc, const AssociatorConfig& cfg, double scan_period) {
  Associator a(RadarFrame(SceneConfig{}.site), cfg);
  RecordingAssociation out;
  std::size_t pi = 0, ai = 0;
  const double t0 = SceneConfig{}.t0;
  for (double end = t0 + scan_period; pi < sc.plots.size(); end += scan_period) {
    while (ai < sc.adsb.size() && sc.adsb[ai].time <= end) a.add_adsb(sc.adsb[ai++]);
    std::vector<RadarPlot> scan;
    while (pi < sc.plots.size() && sc.plots[pi].time <= end) scan.push_back(sc.plots[pi++]);
    auto ev = a.add_scan(scan);
    out.events.insert(out.events.end(), ev.begin(), ev.end());
    auto pr = a.take_matched_pairs();
    out.pairs.insert(out.pairs.end(), pr.begin(), pr.end());
  }
  while (ai < sc.adsb.size()) a.add_adsb(sc.adsb[ai++]);
  auto ev = a.add_scan({});
  out.events.insert(out.events.end(), ev.begin(), ev.end());
  ev = a.flush();
  out.events.insert(out.events.end(), ev.begin(), ev.end());
  auto pr = a.take_matched_pairs();
  out.pairs.insert(out.pairs.end(), pr.begin(), pr.end());
  return out;
}

}  // namespace

TEST(Associator, MultiFlightSceneHasHighPrecisionAndRecall) {
  SceneConfig sc_cfg;  // 4 s scans, 150/150/200 m noise, (250, -300, 350) m offset
  if (const char* e = std::getenv("RADREG_SCENE_SEED")) sc_cfg.seed = static_cast<std::uint32_t>(std::atoi(e));
  if (const char* e = std::getenv("RADREG_SCENE_NOISE")) sc_cfg.radar_sigma_m.setConstant(std::atof(e));
  const Scene sc = make_scene(multi_flight_targets(), sc_cfg);
  const RadarFrame frame(sc_cfg.site);
  const auto run = associate_recording(frame, {}, sc.plots, sc.adsb);
  AssociationTimeline tl;
  tl.apply(run.events);
  const Score s = score(sc, tl);
  std::printf("plots %zu (coop %zu), associated %zu, correct %zu: precision %.4f recall %.4f, "
              "%zu events, %zu pairs\n",
              sc.plots.size(), s.coop_plots, s.associated, s.correct, s.precision(), s.recall(),
              run.events.size(), run.pairs.size());
  EXPECT_GE(s.precision(), 0.995);
  EXPECT_GE(s.recall(), 0.98);
  EXPECT_EQ(s.noncoop_associated, 0u);
  for (const auto& e : run.events) {
    EXPECT_TRUE(sc.truth.at(e.track).has_value()) << "non-cooperative track " << e.track;
    if (e.kind == AssociationEventKind::kStarted) {
      EXPECT_EQ(e.icao24, *sc.truth.at(e.track)) << "track " << e.track;
      EXPECT_GE(e.tmp, 0.85);
    }
  }
  // One association per cooperative track, none ever ended before the end of the recording.
  EXPECT_EQ(tl.tracks().size(), 14u);
  for (TrackNumber t : tl.tracks()) EXPECT_EQ(tl.intervals(t).size(), 1u) << "track " << t;

  // Every pair belongs to the right flight, and its ADS-B is the truth at the plot time to
  // within the ADS-B noise (5 m per axis, smoothed by the spline).
  const auto targets = multi_flight_targets();
  std::map<TrackNumber, const SceneTarget*> by_track;
  for (const auto& t : targets) by_track[t.track] = &t;
  ASSERT_GT(run.pairs.size(), s.correct * 9 / 10);
  double worst = 0.0;
  for (const auto& m : run.pairs) {
    ASSERT_EQ(m.icao24, *sc.truth.at(m.track_number));
    const Eigen::Vector3d truth = by_track[m.track_number]->enu(m.time - sc_cfg.t0);
    worst = std::max(worst, (m.adsb_enu_m - truth).norm());
  }
  EXPECT_LT(worst, 30.0);
}

TEST(Associator, CrossingFlightIsNeverTakenForTheTrackedOne) {
  // A and B cross exactly (same point, same time, same height); radar tracks of both.
  using V = Eigen::Vector3d;
  // A flies east along y = 50 km, B north along x = 110 km; both reach (110, 50) km at
  // s = 170 km / 230 m/s = 739 s.
  std::vector<SceneTarget> t{
      {1, kA, straight(V(-60e3, 50e3, 9000), V(230, 0, 0))},
      {2, kB, straight(V(110e3, -120e3, 9000), V(0, 230, 0))},
  };
  SceneConfig c;
  c.duration_s = 1200.0;  // both stay in coverage (A ends 222 km out)
  for (std::uint32_t seed : {1u, 2u, 3u, 4u}) {
    c.seed = seed;
    const Scene sc = make_scene(t, c);
    const auto run = associate_recording(RadarFrame(c.site), {}, sc.plots, sc.adsb);
    AssociationTimeline tl;
    tl.apply(run.events);
    // Never the wrong flight, and the association holds through the crossing.
    for (const auto& p : sc.plots) {
      const auto got = tl.flight_at(p.track_number, p.time);
      if (got) {
        EXPECT_EQ(*got, *sc.truth.at(p.track_number)) << "seed " << seed;
      }
    }
    // The crossing was seen: two flights shared gates, and some points were ambiguous.
    EXPECT_GT(run.stats.clusterings, 5u);
    EXPECT_GT(run.stats.ambiguous, 0u);
    std::printf("seed %u: %zu clusterings, %zu ambiguous, %zu votes\n", seed,
                run.stats.clusterings, run.stats.ambiguous, run.stats.votes);
    ASSERT_EQ(tl.intervals(1).size(), 1u) << "seed " << seed;
    ASSERT_EQ(tl.intervals(2).size(), 1u) << "seed " << seed;
    EXPECT_LT(tl.intervals(1)[0].begin, c.t0 + 100.0);
    EXPECT_EQ(tl.intervals(1)[0].end, std::numeric_limits<double>::infinity());
    EXPECT_EQ(tl.intervals(2)[0].end, std::numeric_limits<double>::infinity());
  }
}

TEST(Associator, FormationFlightKeepsItsAssociations) {
  // A and B fly side by side, 300 m apart at the same height and speed, for 400 s (five TMP
  // windows): a gate holds ~2 km of each flight along track, so K-Medoids splits the pair along
  // track and the radar points' clusters mix both flights (ambiguous, no vote). With no evidence
  // either way the associations made before the formation must hold, and neither track may take
  // the other's flight when they separate.
  using V = Eigen::Vector3d;
  const double tan10 = std::tan(10.0 * M_PI / 180.0);
  Trajectory b = [tan10](double s) {
    const double lateral = s < 300.0 ? (300.0 - s) * 220.0 * tan10 : s > 700.0 ? (s - 700.0) * 220.0 * tan10 : 0.0;
    return V(-100e3 + 220.0 * s, 40e3 + 300.0 + lateral, 9000.0);
  };
  std::vector<SceneTarget> t{{1, kA, straight(V(-100e3, 40e3, 9000), V(220, 0, 0))}, {2, kB, b}};
  SceneConfig c;
  c.duration_s = 1100.0;
  c.radar_offset_m.setZero();  // clean votes up to the formation: only the ambiguity is tested
  c.radar_sigma_m.setConstant(50.0);
  for (std::uint32_t seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
    c.seed = seed;
    const Scene sc = make_scene(t, c);
    const auto run = associate_recording(RadarFrame(c.site), {}, sc.plots, sc.adsb);
    AssociationTimeline tl;
    tl.apply(run.events);
    EXPECT_GT(run.stats.ambiguous, 100u) << "seed " << seed;  // the formation was ambiguous
    for (const auto& p : sc.plots) {
      const auto got = tl.flight_at(p.track_number, p.time);
      if (got) {
        EXPECT_EQ(*got, *sc.truth.at(p.track_number)) << "seed " << seed;
      }
    }
    for (TrackNumber tr : {1u, 2u}) {
      ASSERT_EQ(tl.intervals(tr).size(), 1u) << "seed " << seed << " track " << tr;
      EXPECT_LT(tl.intervals(tr)[0].begin, c.t0 + 100.0);
      EXPECT_EQ(tl.intervals(tr)[0].end, std::numeric_limits<double>::infinity());
    }
  }
}

TEST(Associator, ReportsEndsOfAssociations) {
  using V = Eigen::Vector3d;
  std::vector<SceneTarget> t;
  // Track 1 follows P, then at s = 600 the radar track swaps onto Q (which has no radar track of
  // its own, 20 km away).
  SceneTarget swap{1, 0xb00001, straight(V(-100e3, 30e3, 9000), V(220, 0, 0))};
  swap.swap_to = straight(V(-100e3, 50e3, 9000), V(220, 0, 0));
  swap.swap_icao24 = 0xb00002;
  swap.switch_s = 600.0;
  t.push_back(swap);
  SceneTarget q{900, 0xb00002, straight(V(-100e3, 50e3, 9000), V(220, 0, 0))};
  q.radar = false;
  t.push_back(q);
  // Track 3: flight R stops sending ADS-B at s = 900 while the radar keeps tracking it.
  SceneTarget r{3, 0xb00003, straight(V(50e3, -80e3, 7000), V(0, 200, 0))};
  r.adsb_end_s = 900.0;
  t.push_back(r);
  // Track 4: the radar loses the target at s = 1000.
  SceneTarget lost{4, 0xb00004, straight(V(-30e3, -90e3, 5000), V(150, 50, 0))};
  lost.end_s = 1000.0;
  t.push_back(lost);
  SceneConfig c;
  c.duration_s = 1500.0;
  const Scene sc = make_scene(t, c);
  const auto run = associate_recording(RadarFrame(c.site), {}, sc.plots, sc.adsb);

  auto find = [&](TrackNumber tr, AssociationEventKind k, Icao24 f) -> const AssociationEvent* {
    for (const auto& e : run.events)
      if (e.track == tr && e.kind == k && e.icao24 == f) return &e;
    return nullptr;
  };
  using K = AssociationEventKind;
  using R = AssociationEndReason;
  // The swap: P ends within 5 scans (4 wrong votes take TMP below 85 % of 20); Q starts once it
  // reaches 85 % of the window (17 of 20 plots, ~70-80 s).
  ASSERT_TRUE(find(1, K::kStarted, 0xb00001));
  const auto* e1 = find(1, K::kEnded, 0xb00001);
  ASSERT_TRUE(e1);
  EXPECT_GT(e1->time, c.t0 + 600.0);
  EXPECT_LT(e1->time, c.t0 + 600.0 + 5 * 4.0 + 4.0);
  EXPECT_TRUE(e1->reason == R::kOtherFlightWins || e1->reason == R::kTmpBelowThreshold);
  const auto* s1 = find(1, K::kStarted, 0xb00002);
  ASSERT_TRUE(s1);
  EXPECT_GT(s1->time, c.t0 + 600.0 + 60.0);
  EXPECT_LT(s1->time, c.t0 + 600.0 + 84.0);
  EXPECT_GE(s1->tmp, 0.85);
  // The flight leaves: no ADS-B, the radar point has no candidate, TMP falls below 85 %.
  const auto* e3 = find(3, K::kEnded, 0xb00003);
  ASSERT_TRUE(e3);
  EXPECT_EQ(e3->reason, R::kTmpBelowThreshold);
  EXPECT_GT(e3->time, c.t0 + 900.0);
  EXPECT_LT(e3->time, c.t0 + 900.0 + 5 * 4.0 + 4.0);
  // The radar track is lost: dropped after the 60 s timeout.
  const auto* e4 = find(4, K::kEnded, 0xb00004);
  ASSERT_TRUE(e4);
  EXPECT_EQ(e4->reason, R::kTrackTimeout);
  EXPECT_NEAR(e4->time, c.t0 + 1000.0 + 60.0, 4.0);
}

TEST(Associator, OneFlightOneTrack) {
  // Two radar tracks on the same aircraft (a duplicated track): the first to reach the threshold
  // keeps the flight, the other never takes it with an equal TMP.
  using V = Eigen::Vector3d;
  std::vector<SceneTarget> t{{1, 0xc00001, straight(V(-50e3, 60e3, 9000), V(200, 0, 0))},
                             {2, std::nullopt, straight(V(-50e3, 60e3, 9000), V(200, 0, 0))}};
  SceneConfig c;
  c.duration_s = 600.0;
  const Scene sc = make_scene(t, c);
  Associator a(RadarFrame(c.site));
  std::vector<AssociationEvent> ev;
  std::size_t ai = 0;
  for (const auto& p : sc.plots) {
    while (ai < sc.adsb.size() && sc.adsb[ai].time <= p.time) a.add_adsb(sc.adsb[ai++]);
    auto e = a.add_scan(std::span(&p, 1));
    ev.insert(ev.end(), e.begin(), e.end());
  }
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev.front().kind, AssociationEventKind::kStarted);
  const TrackNumber owner = ev.front().track;
  for (const auto& e : ev) EXPECT_EQ(e.track, owner);
  EXPECT_EQ(a.track_of(0xc00001), owner);
  EXPECT_EQ(a.flight_of(owner), 0xc00001u);
  EXPECT_FALSE(a.flight_of(owner == 1 ? 2 : 1));
  // Both tracks vote for the flight: the state shows it.
  const auto other = a.state(owner == 1 ? 2 : 1);
  ASSERT_TRUE(other);
  EXPECT_FALSE(other->associated);
  EXPECT_EQ(other->best_icao24, 0xc00001u);
  EXPECT_GE(other->best_tmp, 0.85);
}

TEST(Associator, IncrementalRunsAgreeWhateverTheBatching) {
  const Scene sc = make_scene(multi_flight_targets(), SceneConfig{});
  const RadarFrame frame(SceneConfig{}.site);
  const auto a = associate_recording(frame, {}, sc.plots, sc.adsb, 1.0);
  const auto b = associate_recording(frame, {}, sc.plots, sc.adsb, 0.25);
  const auto live = run_live(sc, {}, 4.0);
  for (const auto* other : {&b, &live}) {
    ASSERT_EQ(a.events.size(), other->events.size());
    for (std::size_t i = 0; i < a.events.size(); ++i) {
      EXPECT_EQ(a.events[i].track, other->events[i].track);
      EXPECT_EQ(a.events[i].icao24, other->events[i].icao24);
      EXPECT_EQ(a.events[i].kind, other->events[i].kind);
      EXPECT_EQ(a.events[i].time, other->events[i].time);
    }
    ASSERT_EQ(a.pairs.size(), other->pairs.size());
    for (std::size_t i = 0; i < a.pairs.size(); ++i) {
      EXPECT_EQ(a.pairs[i].time, other->pairs[i].time);
      EXPECT_EQ(a.pairs[i].adsb_enu_m, other->pairs[i].adsb_enu_m);
    }
  }
}

TEST(Associator, StateMemoryAndBookkeeping) {
  const Scene sc = make_scene(multi_flight_targets(), SceneConfig{});
  AssociatorConfig cfg;
  Associator a(RadarFrame(SceneConfig{}.site), cfg);
  std::size_t ai = 0, max_gate = 0, max_adsb = 0;
  const double t0 = SceneConfig{}.t0;
  std::size_t pi = 0;
  for (double end = t0 + 4.0; pi < sc.plots.size(); end += 4.0) {
    while (ai < sc.adsb.size() && sc.adsb[ai].time <= end) a.add_adsb(sc.adsb[ai++]);
    std::vector<RadarPlot> scan;
    while (pi < sc.plots.size() && sc.plots[pi].time <= end) scan.push_back(sc.plots[pi++]);
    if (!scan.empty()) {
      RadarPlot raw = scan.front();
      raw.has_track_number = false;  // a raw plot with no track: ignored, counted
      scan.push_back(raw);
    }
    a.add_scan(scan);
    max_gate = std::max(max_gate, a.stats().gate_points);
    max_adsb = std::max(max_adsb, a.adsb().point_count());
    EXPECT_LE(a.stats().pending_plots, 2 * 18u + 18u);  // at most ~2 scans wait
  }
  const auto st = a.stats();
  EXPECT_EQ(st.plots_received, st.plots_processed + st.pending_plots);
  EXPECT_EQ(st.votes + st.ambiguous + st.no_candidate + st.plots_without_track, st.plots_processed);
  EXPECT_GT(st.plots_without_track, 400u);
  EXPECT_GT(st.clusterings, 400u);  // G and H share every gate
  // Gate points: 14 flights x 1 Hz x (gate span 2 x 4 s + waiting <= ~10 s).
  EXPECT_LT(max_gate, 14u * 20u);
  // ADS-B history: 14 flights x 1 Hz x retention (60 s) at most.
  EXPECT_LE(max_adsb, 14u * 62u);
  const auto states = a.states();
  ASSERT_EQ(states.size(), 18u);
  for (const auto& s : states) {
    EXPECT_GT(s.window_plots, 15);
    if (s.track > 100) {
      EXPECT_FALSE(s.associated) << s.track;
      EXPECT_LT(s.best_tmp, 0.85);
    } else {
      EXPECT_TRUE(s.associated) << s.track;
      EXPECT_GE(s.tmp, 0.85);
      EXPECT_EQ(s.icao24, s.best_icao24);
    }
  }
}

TEST(Associator, AnIdentityResetEndsTheAssociationAndRestartsTheVotes) {
  using V = Eigen::Vector3d;
  // Track 1 follows P, then at s = 600 the radar track swaps onto Q (as above); the tracker saw
  // the swap coming (two tracks in one gate) and says so at s = 600.
  SceneTarget swap{1, 0xb00001, straight(V(-100e3, 30e3, 9000), V(220, 0, 0))};
  swap.swap_to = straight(V(-100e3, 50e3, 9000), V(220, 0, 0));
  swap.swap_icao24 = 0xb00002;
  swap.switch_s = 600.0;
  SceneTarget q{900, 0xb00002, straight(V(-100e3, 50e3, 9000), V(220, 0, 0))};
  q.radar = false;
  SceneConfig c;
  c.duration_s = 1200.0;
  const Scene sc = make_scene({swap, q}, c);
  Associator a(RadarFrame(c.site), {});
  a.identity_reset(1, c.t0 + 600.0);
  a.identity_reset(1, c.t0 + 600.0 + 4.0);  // a crossing lasts a few scans: every doubt counts
  std::vector<AssociationEvent> events;
  std::size_t ai = 0;
  for (std::size_t pi = 0; pi < sc.plots.size();) {
    const Time end = sc.plots[pi].time + 4.0;
    while (ai < sc.adsb.size() && sc.adsb[ai].time <= end) a.add_adsb(sc.adsb[ai++]);
    std::vector<RadarPlot> scan;
    while (pi < sc.plots.size() && sc.plots[pi].time < end) scan.push_back(sc.plots[pi++]);
    for (auto& e : a.add_scan(scan)) events.push_back(e);
  }
  for (auto& e : a.flush()) events.push_back(e);
  const AssociationEvent* ended = nullptr;
  const AssociationEvent* restarted = nullptr;
  for (const auto& e : events) {
    if (e.track != 1) continue;
    if (e.kind == AssociationEventKind::kEnded && e.icao24 == 0xb00001 && !ended) ended = &e;
    if (e.kind == AssociationEventKind::kStarted && e.icao24 == 0xb00002 && !restarted) restarted = &e;
  }
  // P's association ends at the first plot at or after the doubt, not when the votes run out
  ASSERT_TRUE(ended);
  EXPECT_EQ(ended->reason, AssociationEndReason::kIdentityUncertain);
  EXPECT_GE(ended->time, c.t0 + 600.0);
  EXPECT_LT(ended->time, c.t0 + 600.0 + 4.0);
  // Q is associated on the fresh votes alone, after the second doubt
  ASSERT_TRUE(restarted);
  EXPECT_GT(restarted->time, c.t0 + 604.0);
  // no other association in between: P never comes back
  for (const auto& e : events)
    if (e.track == 1 && e.kind == AssociationEventKind::kStarted && e.time > c.t0 + 600.0) {
      EXPECT_EQ(e.icao24, 0xb00002u);
    }
}

TEST(Associator, TheModeSAddressDecidesInTheGateAndIsNeverTrustedOutsideIt) {
  // A and B fly side by side 300 m apart from the start (a formation: the clustering alone
  // cannot tell them apart), and the radar's plots carry their Mode S addresses: the address
  // decides every vote, both tracks are associated at once and never swapped.
  using V = Eigen::Vector3d;
  std::vector<SceneTarget> t{{1, kA, straight(V(-100e3, 40e3, 9000), V(220, 0, 0))},
                             {2, kB, straight(V(-100e3, 40.3e3, 9000), V(220, 0, 0))},
                             {3, kC, straight(V(50e3, -60e3, 7000), V(0, 200, 0))}};
  SceneConfig c;
  c.duration_s = 600.0;
  c.radar_offset_m.setZero();
  c.radar_sigma_m.setConstant(50.0);
  Scene sc = make_scene(t, c);
  for (auto& p : sc.plots) {
    p.has_address = true;
    p.address = *sc.truth.at(p.track_number);
  }
  {
    const auto run = associate_recording(RadarFrame(c.site), {}, sc.plots, sc.adsb);
    AssociationTimeline tl;
    tl.apply(run.events);
    for (TrackNumber tr : {1u, 2u, 3u}) {
      ASSERT_EQ(tl.intervals(tr).size(), 1u) << "track " << tr;
      EXPECT_EQ(tl.intervals(tr)[0].icao24, *sc.truth.at(tr));
      EXPECT_LT(tl.intervals(tr)[0].begin, c.t0 + 100.0);
    }
    EXPECT_GT(run.stats.address_decided, 20u);  // the formation's ambiguous clusters
    EXPECT_EQ(run.stats.address_out_of_gate, 0u);
  }
  // Track 3's replies now carry A's address (a garbled or forged reply, or an aircraft whose
  // ADS-B lies 100 km away): A's ADS-B is never in track 3's gate, so the address gives no vote
  // and contradicts C's: track 3 is never associated, and every such plot is counted.
  for (auto& p : sc.plots)
    if (p.track_number == 3) p.address = kA;
  const auto run = associate_recording(RadarFrame(c.site), {}, sc.plots, sc.adsb);
  AssociationTimeline tl;
  tl.apply(run.events);
  EXPECT_TRUE(tl.intervals(3).empty());
  std::size_t plots3 = 0;
  for (const auto& p : sc.plots) plots3 += p.track_number == 3;
  EXPECT_GE(run.stats.address_out_of_gate, plots3 * 9 / 10);
  EXPECT_GE(run.stats.address_disagreements, plots3 * 9 / 10);  // C's votes overruled
  ASSERT_EQ(tl.intervals(1).size(), 1u);
  EXPECT_EQ(tl.intervals(1)[0].icao24, kA);
}
