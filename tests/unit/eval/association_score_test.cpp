// Scoring arithmetic on a tiny hand-made scenario (no simulator, no associator).
#include "eval/association_score.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace radreg;

namespace {

constexpr Icao24 kA = 0xa, kB = 0xb, kC = 0xc, kD = 0xd, kE = 0xe;

// Five flights, one radar track each, plots every 4 s from t = 0:
//   0: cooperative A, track 100, 10 plots, ADS-B only up to t = 28 (plots at 32 and 36 have none);
//   1: cooperative B, track 101, 10 plots;
//   2: non-cooperative C, track 102, 10 plots (no ADS-B);
//   3: cooperative D, track 103, 3 plots (short);
//   4: cooperative E, track 104, 10 plots.
struct Case {
  SimOutput sim;
  std::vector<std::optional<Icao24>> decisions;
};

Case make_case() {
  Case c;
  const Icao24 icao[] = {kA, kB, kC, kD, kE};
  const int nplots[] = {10, 10, 10, 3, 10};
  for (std::size_t f = 0; f < 5; ++f) {
    SimFlight fl;
    fl.icao24 = icao[f];
    fl.cooperative = f != 2;
    c.sim.flights.push_back(fl);
  }
  c.sim.radars.resize(1);
  std::vector<SimPlot>& plots = c.sim.radars[0].plots;
  for (std::size_t f = 0; f < 5; ++f) {
    for (int k = 0; k < nplots[f]; ++k) {
      SimPlot p;
      p.true_enu = Vec3::Zero();
      p.flight = f;
      p.plot.has_track_number = true;
      p.plot.track_number = static_cast<TrackNumber>(100 + f);
      p.plot.time = 4.0 * k;
      plots.push_back(p);
    }
    if (!c.sim.flights[f].cooperative) continue;
    const double last = f == 0 ? 28.0 : 4.0 * (nplots[f] - 1);
    for (double t = 0.0; t <= last; t += 1.0) {
      SimAdsb a;
      a.flight = f;
      a.report.icao24 = icao[f];
      a.report.time = t;
      c.sim.adsb.push_back(a);
    }
  }
  c.decisions.resize(plots.size());
  auto decide = [&](std::size_t f, int k, Icao24 a) {
    for (std::size_t i = 0; i < plots.size(); ++i)
      if (plots[i].flight == f && plots[i].plot.time == 4.0 * k) c.decisions[i] = a;
  };
  for (int k = 4; k < 10; ++k) decide(0, k, kA);   // A: right from the 5th plot on
  for (int k = 0; k < 2; ++k) decide(1, k, kB);    // B: right, then wrong (A), then right
  for (int k = 2; k < 5; ++k) decide(1, k, kA);
  for (int k = 5; k < 10; ++k) decide(1, k, kB);
  for (int k = 3; k < 5; ++k) decide(2, k, kD);    // the non-cooperative target taken for D
  return c;
}

}  // namespace

TEST(AssociationScore, PrecisionAndRecallArithmetic) {
  const Case c = make_case();
  const AssociationScore s = score_association(c.sim, c.decisions);

  // per plot
  EXPECT_EQ(s.plots, 43u);
  EXPECT_EQ(s.plots_with_adsb, 8u + 10u + 0u + 3u + 10u);
  EXPECT_EQ(s.associated_plots, 6u + 10u + 2u);
  EXPECT_EQ(s.correct_plots, 6u + 7u);
  EXPECT_EQ(s.correct_plots_with_adsb, 4u + 7u);  // A's plots at 32 and 36 had no ADS-B
  EXPECT_EQ(s.noncoop_associated_plots, 2u);
  EXPECT_DOUBLE_EQ(s.plot_precision, 13.0 / 18.0);
  EXPECT_DOUBLE_EQ(s.plot_recall, 11.0 / 31.0);

  // per track
  EXPECT_EQ(s.tracks, 5u);
  EXPECT_EQ(s.cooperative_tracks, 4u);
  EXPECT_EQ(s.noncooperative_tracks, 1u);
  EXPECT_EQ(s.short_tracks, 1u);     // D: 3 plots with ADS-B < min_plots 5
  EXPECT_EQ(s.eligible_tracks, 3u);  // A, B, E
  EXPECT_EQ(s.tracks_associated, 3u);
  EXPECT_EQ(s.associations, 4u);     // (100, A), (101, A), (101, B), (102, D)
  EXPECT_EQ(s.correct_associations, 2u);
  EXPECT_DOUBLE_EQ(s.track_precision, 0.5);
  EXPECT_EQ(s.recalled_tracks, 2u);  // E never associated
  EXPECT_DOUBLE_EQ(s.track_recall, 2.0 / 3.0);
  EXPECT_EQ(s.majority_tracks, 2u);  // A 4/8 = 50 %, B 7/10
  EXPECT_EQ(s.noncoop_tracks_associated, 1u);
  EXPECT_EQ(s.intervals, 0u);  // no timeline

  ASSERT_EQ(s.per_track.size(), 5u);
  const auto& a = s.per_track[0];
  EXPECT_EQ(a.track, 100u);
  EXPECT_EQ(a.icao24, kA);
  EXPECT_EQ(a.plots_with_adsb, 8u);
  ASSERT_TRUE(a.first_correct.has_value());
  EXPECT_DOUBLE_EQ(*a.first_correct, 16.0);
  EXPECT_TRUE(a.recalled && a.majority);
  const auto& b = s.per_track[1];
  EXPECT_EQ(b.flights, (std::vector<Icao24>{kA, kB}));
  EXPECT_EQ(b.wrong_plots, 3u);
  EXPECT_FALSE(s.per_track[2].eligible);
  EXPECT_FALSE(s.per_track[2].cooperative);
  EXPECT_FALSE(s.per_track[3].eligible);
  EXPECT_TRUE(s.per_track[4].eligible);
  EXPECT_FALSE(s.per_track[4].recalled);

  // a stricter majority: A's 50 % no longer counts
  AssociationScoreConfig strict;
  strict.majority_fraction = 0.6;
  EXPECT_EQ(score_association(c.sim, c.decisions, strict).majority_tracks, 1u);
  // a shorter minimum makes D eligible (and missed)
  AssociationScoreConfig lenient;
  lenient.min_plots = 3;
  const AssociationScore l = score_association(c.sim, c.decisions, lenient);
  EXPECT_EQ(l.eligible_tracks, 4u);
  EXPECT_EQ(l.short_tracks, 0u);
  EXPECT_DOUBLE_EQ(l.track_recall, 0.5);
}

TEST(AssociationScore, NothingAssociatedAndBadInput) {
  Case c = make_case();
  std::vector<std::optional<Icao24>> none(c.sim.radars[0].plots.size());
  const AssociationScore s = score_association(c.sim, none);
  EXPECT_EQ(s.associated_plots, 0u);
  EXPECT_DOUBLE_EQ(s.plot_precision, 1.0);  // nothing claimed, nothing wrong
  EXPECT_DOUBLE_EQ(s.plot_recall, 0.0);
  EXPECT_DOUBLE_EQ(s.track_recall, 0.0);
  EXPECT_EQ(s.tracks_associated, 0u);
  none.pop_back();
  EXPECT_THROW(score_association(c.sim, none), std::invalid_argument);
}

TEST(AssociationScore, TimelineGivesTheSameDecisionsAndCountsIntervals) {
  const Case c = make_case();
  auto ev = [](AssociationEventKind k, TrackNumber tr, Icao24 a, Time t) {
    AssociationEvent e;
    e.kind = k;
    e.track = tr;
    e.icao24 = a;
    e.time = t;
    return e;
  };
  using K = AssociationEventKind;
  AssociationTimeline tl;
  // intervals are [start, end): the plot that ends an association is not associated
  tl.apply(std::vector<AssociationEvent>{
      ev(K::kStarted, 100, kA, 16.0),
      ev(K::kStarted, 101, kB, 0.0), ev(K::kEnded, 101, kB, 8.0),
      ev(K::kStarted, 101, kA, 8.0), ev(K::kEnded, 101, kA, 20.0),
      ev(K::kStarted, 101, kB, 20.0),
      ev(K::kStarted, 102, kD, 12.0), ev(K::kEnded, 102, kD, 20.0),
  });
  EXPECT_EQ(plot_decisions(c.sim, tl), c.decisions);
  const AssociationScore from_tl = score_association(c.sim, tl);
  const AssociationScore from_d = score_association(c.sim, c.decisions);
  EXPECT_EQ(from_tl.correct_plots, from_d.correct_plots);
  EXPECT_EQ(from_tl.associations, from_d.associations);
  EXPECT_DOUBLE_EQ(from_tl.track_precision, from_d.track_precision);
  EXPECT_EQ(from_tl.intervals, 5u);
  EXPECT_EQ(from_tl.wrong_intervals, 2u);  // (101, A) and the non-cooperative (102, D)
}
