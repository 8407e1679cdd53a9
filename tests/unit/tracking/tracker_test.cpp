// The tracker: M-of-N logic and miss deletion of radreg's own tracks on plots without radar track
// numbers (a multi-target scenario with clutter on a rotating radar), radar-numbered tracks and
// the renumbering continuity.
#include "tracking/tracker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include "test_util.hpp"
#include "tracking/deleter.hpp"
#include "tracking/initiator.hpp"

namespace radreg {
namespace {

const MeasurementNoise kNoise{40.0, 0.1, 0.15};
constexpr double kScan = 4.0;

HitHistory history(std::initializer_list<bool> seq) {
  HitHistory h;
  for (bool b : seq) h.record(b);
  return h;
}

TEST(MofNInitiator, TwoOfThree) {
  const MofNInitiator ini({2, 3});
  EXPECT_FALSE(ini.confirms(history({true})));
  EXPECT_FALSE(ini.fails(history({true})));
  EXPECT_TRUE(ini.confirms(history({true, true})));
  EXPECT_FALSE(ini.fails(history({true, false})));
  EXPECT_TRUE(ini.confirms(history({true, false, true})));
  EXPECT_TRUE(ini.fails(history({true, false, false})));
  EXPECT_THROW(MofNInitiator({4, 3}), std::invalid_argument);
  EXPECT_THROW(MofNInitiator({0, 3}), std::invalid_argument);
}

TEST(MofNInitiator, ThreeOfFiveResolvesWithinFive) {
  const MofNInitiator ini({3, 5});
  // Every sequence of 5 opportunities starting with a hit is confirmed or failed by its end, and
  // never both.
  for (unsigned code = 0; code < 16; ++code) {
    HitHistory h;
    h.record(true);
    bool confirmed = false, failed = false;
    for (int k = 0; k < 4 && !confirmed && !failed; ++k) {
      h.record((code >> k) & 1u);
      confirmed = ini.confirms(h);
      failed = ini.fails(h);
      EXPECT_FALSE(confirmed && failed);
    }
    EXPECT_TRUE(confirmed || failed) << code;
    EXPECT_EQ(confirmed, h.hits >= 3) << code;
  }
  EXPECT_EQ(history({true, false, true, true}).hits_in_last(2), 2);
  EXPECT_EQ(history({true, false, true, true}).hits_in_last(3), 2);
  EXPECT_EQ(history({true, false, false}).consecutive_misses, 2);
}

TEST(MissDeleter, ConsecutiveMissesAndCovariance) {
  const MissDeleter del({3, 0.0});
  const Cov6 p = Cov6::Identity() * 100.0;
  EXPECT_FALSE(del.deletes(history({true, false, false}), p));
  EXPECT_TRUE(del.deletes(history({true, false, false, false}), p));
  EXPECT_FALSE(del.deletes(history({false, false, true, false}), p));
  const MissDeleter cov({10, 1000.0});
  EXPECT_FALSE(cov.deletes(history({true}), Cov6::Identity() * 1e5));   // √(3e5) = 548 m
  EXPECT_TRUE(cov.deletes(history({true}), Cov6::Identity() * 1e6));    // 1732 m
  EXPECT_THROW(MissDeleter({0, 0.0}), std::invalid_argument);
}

/// A rotating radar: plots of one scan are sorted by azimuth, each at scan start + az/360·T.
struct Plot {
  Time t;
  Polar z;
  int target;  // −1 for clutter
};

struct Target {
  Vec3 p0, v;         // ENU position at t = 0, velocity
  double end_s;       // stops being detected after this time
  Vec3 at(Time t) const { return p0 + v * t; }
};

std::vector<Target> targets() {
  return {
      {{-40e3, 80e3, 8000.0}, {200.0, 0.0, 0.0}, 80.0},
      {{60e3, 60e3, 10000.0}, {-150.0, -150.0, 0.0}, 80.0},
      {{30e3, -90e3, 6000.0}, {0.0, 220.0, 5.0}, 80.0},
      {{-100e3, -20e3, 11000.0}, {180.0, 90.0, 0.0}, 120.0},
      {{-70e3, 40e3, 4000.0}, {-120.0, 160.0, -5.0}, 120.0},
      // two aircraft 8 km apart flying in parallel
      {{90e3, -30e3, 9000.0}, {-230.0, 0.0, 0.0}, 120.0},
      {{90e3, -38e3, 9000.0}, {-230.0, 0.0, 0.0}, 120.0},
  };
}

std::vector<Plot> scan_plots(int scan, const std::vector<Target>& tg, double pd, int clutter,
                             std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Plot> plots;
  const Time t0 = kScan * scan;
  for (int i = 0; i < static_cast<int>(tg.size()); ++i) {
    // Detection time: when the beam crosses the target's azimuth (one fixed-point step is enough).
    const double az = enu_to_polar(tg[i].at(t0)).azimuth_deg;
    const Time t = t0 + kScan * az / 360.0;
    if (t > tg[i].end_s || u(rng) > pd) continue;
    plots.push_back({t, test::measure(tg[i].at(t), kNoise, rng), i});
  }
  for (int c = 0; c < clutter; ++c) {
    Polar z{20e3 + 130e3 * u(rng), 360.0 * u(rng), 10.0 * u(rng)};
    plots.push_back({t0 + kScan * z.azimuth_deg / 360.0, z, -1});
  }
  std::sort(plots.begin(), plots.end(), [](const Plot& a, const Plot& b) { return a.t < b.t; });
  return plots;
}

struct ScenarioStats {
  int clutter_plots = 0;
  int false_tracks = 0;  // confirmed tracks fed mostly by clutter
  int confirmed_left = 0;
};

TrackerConfig own_config(MofNConfig confirm, int max_misses) {
  TrackerConfig c;
  c.scan_period_s = kScan;
  c.numbering = NumberingPolicy::kOwn;
  c.filter.model = FilterModel::kCv;
  c.own.confirm = confirm;
  c.own.max_misses = max_misses;
  return c;
}

/// Radar-numbered tracks with the CV output filter.
TrackerConfig numbered_config() {
  TrackerConfig c;
  c.scan_period_s = kScan;
  c.filter.model = FilterModel::kCv;
  return c;
}

RadarPlot untracked() { return RadarPlot{}; }

/// 45 scans (180 s) of the targets above, Pd = 0.9, 30 clutter plots per scan uniform in range
/// 20–150 km, azimuth, elevation 0–10°. Asserts what must hold for any M-of-N setting.
ScenarioStats run_scenario(const TrackerConfig& cfg, std::uint64_t seed) {
  const std::vector<Target> tg = targets();
  std::mt19937_64 rng(seed);
  Tracker tracker(cfg);
  std::map<int, std::set<TrackNumber>> numbers_of_target;     // confirmed numbers fed by a target
  std::map<TrackNumber, std::map<int, int>> plots_of_number;  // number → target → plot count
  std::map<TrackNumber, int> deleted_at_scan;
  std::map<int, int> last_detected_scan;
  ScenarioStats st;
  constexpr int kScans = 45;
  for (int scan = 0; scan < kScans; ++scan) {
    for (const Plot& p : scan_plots(scan, tg, 0.9, 30, rng)) {
      const TrackUpdate u = tracker.on_plot(untracked(), Measurement{p.t, p.z, kNoise});
      if (p.target < 0) ++st.clutter_plots;
      else last_detected_scan[p.target] = scan;
      if (u.publish()) {
        EXPECT_GE(u.track->number, cfg.own.first_own_number);
        EXPECT_EQ(u.track->owner, NumberOwner::kRadreg);
        ++plots_of_number[u.track->number][p.target];
        if (p.target >= 0) numbers_of_target[p.target].insert(u.track->number);
      }
      tracker.drain_deleted([&](TrackNumber n) { deleted_at_scan[n] = scan; });
    }
    // From the 6th scan on, every live target has exactly one confirmed track at its position.
    if (scan >= 5) {
      const Time t = kScan * (scan + 1);
      for (int i = 0; i < static_cast<int>(tg.size()); ++i) {
        if (t > tg[i].end_s) continue;
        int near = 0;
        for (const auto& [number, by_target] : plots_of_number) {
          const Track* tr = tracker.find(number);
          if (!tr) continue;
          CvFilter f = tr->gate;
          f.predict(t);
          if ((f.position() - tg[i].at(t)).norm() < 1500.0) ++near;
        }
        EXPECT_EQ(near, 1) << "target " << i << " scan " << scan;
      }
    }
  }
  // Each target fed exactly one confirmed track (no breaks, no swaps in the parallel pair), and
  // clutter leaked into it at most twice.
  for (int i = 0; i < static_cast<int>(tg.size()); ++i) {
    EXPECT_EQ(numbers_of_target[i].size(), 1u) << "target " << i;
    if (numbers_of_target[i].empty()) continue;
    EXPECT_LE(plots_of_number[*numbers_of_target[i].begin()][-1], 2) << "target " << i;
  }
  for (const auto& [number, by_target] : plots_of_number) {
    int clutter = 0, total = 0;
    for (const auto& [target, count] : by_target) {
      total += count;
      if (target < 0) clutter += count;
    }
    if (2 * clutter > total) ++st.false_tracks;
  }
  // Deletion: targets 0–2 stop at 80 s, 3–6 at 120 s; their tracks go when the max_misses-th
  // missed scan after their last detection is counted: not before, not much later.
  for (int i = 0; i < static_cast<int>(tg.size()); ++i) {
    if (numbers_of_target[i].empty()) continue;
    const TrackNumber n = *numbers_of_target[i].begin();
    const int last_scan = last_detected_scan[i];
    EXPECT_GE(last_scan, static_cast<int>(tg[i].end_s / kScan) - 3);
    EXPECT_TRUE(deleted_at_scan.count(n)) << "target " << i;
    if (!deleted_at_scan.count(n)) continue;
    EXPECT_GE(deleted_at_scan[n], last_scan + cfg.own.max_misses - 1) << "target " << i;
    EXPECT_LE(deleted_at_scan[n], last_scan + cfg.own.max_misses + 1) << "target " << i;
    EXPECT_EQ(tracker.find(n), nullptr);
  }
  // Tentative tracks resolve within N scans: their count stays bounded by the clutter rate.
  EXPECT_LT(tracker.tentative_count(), static_cast<std::size_t>(cfg.own.confirm.n * 30 + 10));
  st.confirmed_left = static_cast<int>(tracker.confirmed_count());
  return st;
}

TEST(Tracker, TwoOfThreeConfirmsTargetsRarelyClutterDeletesAfterMisses) {
  const ScenarioStats st = run_scenario(own_config({2, 3}, 3), 2024);
  EXPECT_GT(st.clutter_plots, 1300);
  // A clutter plot starts a tentative track that a second clutter plot must hit within 2 scans,
  // inside the gate of a one-plot track: rare, densest at short range. Bound: 1 %.
  EXPECT_LE(st.false_tracks, st.clutter_plots / 100);
  EXPECT_LE(st.confirmed_left, 2);  // only false tracks not yet deleted can remain
  RecordProperty("false_tracks", st.false_tracks);
}

TEST(Tracker, TheDefaultThreeOfFourAlmostNeverConfirmsClutter) {
  const TrackerConfig def;
  const ScenarioStats st = run_scenario(own_config(def.own.confirm, def.own.max_misses), 77);
  EXPECT_LE(st.false_tracks, 1);
  EXPECT_LE(st.confirmed_left, 1);
  RecordProperty("false_tracks", st.false_tracks);
}

TEST(Tracker, TwoOfThreeAndSplitPlots) {
  Tracker tracker(own_config({2, 3}, 3));
  const Vec3 p0(50e3, 50e3, 7000.0), v(-200.0, 50.0, 0.0);
  std::mt19937_64 rng(1);
  auto plot = [&](Time t, const Polar& z) { return tracker.on_plot(untracked(), Measurement{t, z, kNoise}); };
  // Scan 0: the first plot starts a tentative track; a split plot 50 ms later is a duplicate.
  TrackUpdate r = plot(0.0, test::measure(p0, kNoise, rng));
  EXPECT_EQ(r.outcome, TrackOutcome::kTentative);
  EXPECT_FALSE(r.publish());
  r = plot(0.05, test::measure(p0 + 0.05 * v, kNoise, rng));
  EXPECT_EQ(r.outcome, TrackOutcome::kDuplicate);
  // Scan 1 missed; scan 2 confirms (hit, miss, hit).
  r = plot(8.0, test::measure(p0 + 8.0 * v, kNoise, rng));
  EXPECT_EQ(r.outcome, TrackOutcome::kConfirmed);
  ASSERT_TRUE(r.publish());
  const TrackNumber first = r.track->number;
  EXPECT_EQ(first, TrackerConfig{}.own.first_own_number);
  r = plot(12.0, test::measure(p0 + 12.0 * v, kNoise, rng));
  EXPECT_EQ(r.outcome, TrackOutcome::kUpdated);
  EXPECT_EQ(r.track->number, first);
  // A lone plot far away: a second tentative track that fails after two misses.
  r = plot(12.5, Polar{120e3, 200.0, 2.0});
  EXPECT_EQ(r.outcome, TrackOutcome::kTentative);
  EXPECT_EQ(tracker.tentative_count(), 1u);
  plot(12.5 + 4.0 * 2.5 + 0.01, Polar{20e3, 10.0, 2.0});  // second miss of the lone one: it fails
  EXPECT_EQ(tracker.tentative_count(), 1u);               // (the new plot is a new tentative track)
  EXPECT_EQ(tracker.stats().tentative_failed, 1u);
  // The confirmed track survives two misses, goes with the third.
  EXPECT_EQ(tracker.confirmed_count(), 1u);
  plot(12.0 + 4.0 * 3.5 + 0.01, Polar{90e3, 250.0, 2.0});
  EXPECT_EQ(tracker.confirmed_count(), 0u);
  EXPECT_EQ(tracker.find(first), nullptr);
  std::vector<TrackNumber> gone;
  tracker.drain_deleted([&](TrackNumber n) { gone.push_back(n); });
  EXPECT_EQ(gone, std::vector<TrackNumber>{first});
}

TEST(Tracker, TentativeTracksAreBoundedAndCounted) {
  TrackerConfig cfg = own_config({3, 4}, 5);
  cfg.own.max_tentative = 100;
  Tracker tracker(cfg);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // a flood: 2000 false plots in one scan
  for (int k = 0; k < 2000; ++k) {
    const Polar z{1e3 + 200e3 * u(rng), 360.0 * u(rng), 8.0 * u(rng)};
    tracker.on_plot(untracked(), Measurement{k * kScan / 2000.0, z, kNoise});
  }
  EXPECT_EQ(tracker.tentative_count(), 100u);
  EXPECT_GT(tracker.stats().capped, 1800u);
}

/// Feeds one untracked, noise-free plot per aircraft per scan (each at its beam time) and returns
/// the output numbers of the confirmed tracks whose identity came in doubt, with the times.
std::vector<std::pair<TrackNumber, Time>> doubts_of(Tracker& tracker, const std::vector<Target>& tg, int scans,
                                                    std::mt19937_64& rng) {
  std::vector<std::pair<TrackNumber, Time>> doubts;
  for (int scan = 0; scan < scans; ++scan) {
    std::vector<Plot> plots = scan_plots(scan, tg, 1.0, 0, rng);
    for (const Plot& p : plots) {
      tracker.on_plot(untracked(), Measurement{p.t, p.z, kNoise});
      tracker.drain_identity_doubts([&](TrackNumber n, Time t) { doubts.emplace_back(n, t); });
    }
  }
  return doubts;
}

TEST(Tracker, TwoTracksInOneGateAreBothInDoubt) {
  // two aircraft crossing at right angles at (0, 100 km) at t = 100 s: around the crossing a plot
  // falls in both tracks' gates, and neither association can be trusted from then on
  const std::vector<Target> crossing = {
      {{-20e3, 100e3, 9000.0}, {200.0, 0.0, 0.0}, 1e9},
      {{0.0, 80e3, 9000.0}, {0.0, 200.0, 0.0}, 1e9},
  };
  Tracker tracker(own_config({3, 4}, 5));
  std::mt19937_64 rng(11);
  const auto doubts = doubts_of(tracker, crossing, 50, rng);
  ASSERT_FALSE(doubts.empty());
  std::set<TrackNumber> numbers;
  for (const auto& [n, t] : doubts) {
    numbers.insert(n);
    EXPECT_NEAR(t, 100.0, 30.0);  // only around the crossing
  }
  EXPECT_EQ(numbers.size(), 2u);
  EXPECT_GE(tracker.stats().identity_doubts, 1u);

  // the same two aircraft 20 km apart never cross: no doubt
  const std::vector<Target> apart = {
      {{-20e3, 100e3, 9000.0}, {200.0, 0.0, 0.0}, 1e9},
      {{0.0, 60e3, 9000.0}, {200.0, 0.0, 0.0}, 1e9},
  };
  Tracker quiet(own_config({3, 4}, 5));
  EXPECT_TRUE(doubts_of(quiet, apart, 50, rng).empty());
}

TEST(Tracker, ATrackThatJumpsToAnotherAircraftIsInDoubt) {
  // aircraft A's plots end at t = 100 s, where B's begin, B flying 45° off A's heading: its
  // plots reach A's track only through the manoeuvre gate — a jump to another aircraft as far as
  // the tracker can tell (or a sharp turn), so the track's identity is in doubt
  const double vb = 200.0 / std::numbers::sqrt2;
  const std::vector<Target> tg = {
      {{-20e3, 100e3, 9000.0}, {200.0, 0.0, 0.0}, 100.0},
      {{-100.0 * vb, 100e3 - 100.0 * vb, 9000.0}, {vb, vb, 0.0}, 1e9},
  };
  // B exists only from t ≈ 100 s on (before that it is "not detected": start it late)
  Tracker tracker(own_config({3, 4}, 5));
  std::mt19937_64 rng(12);
  std::vector<std::pair<TrackNumber, Time>> doubts;
  for (int scan = 0; scan < 40; ++scan) {
    for (const Plot& p : scan_plots(scan, tg, 1.0, 0, rng)) {
      if (p.target == 1 && p.t <= 100.0) continue;
      tracker.on_plot(untracked(), Measurement{p.t, p.z, kNoise});
      tracker.drain_identity_doubts([&](TrackNumber n, Time t) { doubts.emplace_back(n, t); });
    }
  }
  EXPECT_GE(tracker.stats().manoeuvre_gated, 1u);
  ASSERT_FALSE(doubts.empty());
  for (const auto& d : doubts) EXPECT_GT(d.second, 100.0);
}

TEST(Tracker, RadarNumbersStartTracksAtOnceAndRenumberingIsFollowed) {
  Tracker tracker(numbered_config());
  std::mt19937_64 rng(5);
  const Vec3 p0(40e3, -60e3, 9000.0), v(180.0, 120.0, 0.0);
  const Vec3 q0(-70e3, 20e3, 11000.0), w(-200.0, -40.0, 0.0);
  auto numbered = [](TrackNumber n) {
    RadarPlot p;
    p.has_track_number = true;
    p.track_number = n;
    return p;
  };
  TrackNumber out_a = 0, out_b = 0;
  for (int scan = 0; scan < 30; ++scan) {
    const Time t = kScan * scan;
    // aircraft A changes its radar number from 17 to 42 at scan 15; B keeps 23
    // (a TrackUpdate's track is valid until the next call)
    const TrackUpdate a = tracker.on_plot(numbered(scan < 15 ? 17 : 42), Measurement{t, test::measure(p0 + t * v, kNoise, rng), kNoise});
    ASSERT_TRUE(a.publish());
    if (scan == 0) {
      EXPECT_EQ(a.outcome, TrackOutcome::kStarted);
      out_a = a.track->number;
      EXPECT_EQ(out_a, 17u);
      EXPECT_EQ(a.track->owner, NumberOwner::kRadar);
    }
    if (scan == 15) {
      EXPECT_EQ(a.outcome, TrackOutcome::kRenumbered);
    }
    EXPECT_EQ(a.track->number, out_a) << scan;
    const TrackUpdate b = tracker.on_plot(numbered(23), Measurement{t + 1.0, test::measure(q0 + (t + 1.0) * w, kNoise, rng), kNoise});
    ASSERT_TRUE(b.publish());
    if (scan == 0) out_b = b.track->number;
    EXPECT_EQ(b.track->number, out_b) << scan;
  }
  EXPECT_EQ(tracker.stats().renumbered, 1u);
  // a brand-new number far from every silent track is a new track
  const TrackUpdate c = tracker.on_plot(numbered(99), Measurement{200.0, Polar{150e3, 300.0, 3.0}, kNoise});
  EXPECT_EQ(c.outcome, TrackOutcome::kStarted);
  EXPECT_EQ(c.track->number, 99u);
}

TEST(Tracker, APlotFromTheFutureDoesNotBlackOutItsTrack) {
  // a forged plot 29 s ahead on track 17: the next honest plots restart the track instead of
  // being refused as out of order for 29 s
  Tracker tracker(numbered_config());
  std::mt19937_64 rng(9);
  const Vec3 p0(40e3, -60e3, 9000.0), v(180.0, 120.0, 0.0);
  RadarPlot plot;
  plot.has_track_number = true;
  plot.track_number = 17;
  for (int scan = 0; scan < 10; ++scan) {
    const Time t = kScan * scan;
    ASSERT_TRUE(tracker.on_plot(plot, Measurement{t, test::measure(p0 + t * v, kNoise, rng), kNoise}).publish());
  }
  const Time forged = kScan * 10 + 29.0;
  EXPECT_TRUE(tracker.on_plot(plot, Measurement{forged, test::measure(p0 + forged * v, kNoise, rng), kNoise}).publish());
  for (int scan = 10; scan < 14; ++scan) {
    const Time t = kScan * scan;
    const TrackUpdate u = tracker.on_plot(plot, Measurement{t, test::measure(p0 + t * v, kNoise, rng), kNoise});
    EXPECT_TRUE(u.publish()) << scan;
    ASSERT_TRUE(u.track);
    EXPECT_EQ(u.track->number, 17u);
  }
  EXPECT_EQ(tracker.stats().time_resets, 1u);
  // a plot late by less than two scans is still refused (the radar's own jitter is not reset)
  const TrackUpdate late = tracker.on_plot(plot, Measurement{kScan * 13 - 1.0, Polar{72e3, 140.0, 7.0}, kNoise});
  EXPECT_EQ(late.outcome, TrackOutcome::kOutOfOrder);
}

}  // namespace
}  // namespace radreg
