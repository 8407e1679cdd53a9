#include "association/tmp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace radreg;

namespace {

Vote vote_for(Icao24 f) { return {VoteKind::kVote, f, 1}; }
Vote none() { return {VoteKind::kNoCandidate, 0, 0}; }
Vote mixed() { return {VoteKind::kAmbiguous, 0, 2}; }

// A flight's gated ADS-B points: 7 reports 1 s apart along a straight line through `centre`.
std::vector<AdsbPoint> segment(Icao24 id, Eigen::Vector3d centre, Eigen::Vector3d vel) {
  std::vector<AdsbPoint> v;
  for (int k = -3; k <= 3; ++k) {
    AdsbPoint p;
    p.icao24 = id;
    p.time = 100.0 + k;
    p.enu_m = centre + k * vel;
    p.height_m = centre.z();
    v.push_back(p);
  }
  return v;
}

}  // namespace

TEST(TrackMatchWindow, ThresholdEdgeExactly85PercentAssociates) {
  TmpConfig cfg;  // 0.85, 80 s window, min 5 votes, denominator votes + no-candidate
  // 17 votes of 20 plots = 85 %: associates.
  TrackMatchWindow w(cfg);
  for (int i = 0; i < 20; ++i) w.add(4.0 * i, i < 17 ? vote_for(0xa) : none());
  EXPECT_EQ(w.plots(), 20);
  EXPECT_EQ(w.denominator(), 20);
  EXPECT_EQ(w.votes(0xa), 17);
  EXPECT_DOUBLE_EQ(w.tmp(0xa), 0.85);
  EXPECT_TRUE(w.meets(0xa));
  // Just below: 16 of 20 = 80 %; and with a longer window 33 of 39 = 84.6 % (while 34 of 40 =
  // 85.0 % associates).
  TrackMatchWindow below(cfg);
  for (int i = 0; i < 20; ++i) below.add(4.0 * i, i < 16 ? vote_for(0xa) : none());
  EXPECT_FALSE(below.meets(0xa));
  TmpConfig longer = cfg;
  longer.window_s = 1000.0;
  TrackMatchWindow w39(longer), w40(longer);
  for (int i = 0; i < 39; ++i) w39.add(4.0 * i, i < 33 ? vote_for(0xa) : none());
  for (int i = 0; i < 40; ++i) w40.add(4.0 * i, i < 34 ? vote_for(0xa) : none());
  EXPECT_NEAR(w39.tmp(0xa), 33.0 / 39.0, 1e-15);
  EXPECT_FALSE(w39.meets(0xa));  // 84.6 %
  EXPECT_TRUE(w40.meets(0xa));   // 85.0 %
  // Votes for another flight count against as well.
  TrackMatchWindow other(cfg);
  for (int i = 0; i < 20; ++i) other.add(4.0 * i, i < 17 ? vote_for(0xa) : vote_for(0xb));
  EXPECT_TRUE(other.meets(0xa));
  other.add(80.0, vote_for(0xb));  // slides: the first vote for 0xa leaves, 16/20
  EXPECT_FALSE(other.meets(0xa));
  EXPECT_FALSE(other.reaches_threshold(0xa));
}

TEST(TrackMatchWindow, MinVotesAndDenominators) {
  TmpConfig cfg;
  TrackMatchWindow w(cfg);
  for (int i = 0; i < 4; ++i) w.add(4.0 * i, vote_for(1));
  EXPECT_DOUBLE_EQ(w.tmp(1), 1.0);
  EXPECT_TRUE(w.reaches_threshold(1));
  EXPECT_FALSE(w.meets(1));  // 4 < min_votes
  w.add(16.0, vote_for(1));
  EXPECT_TRUE(w.meets(1));

  // Ambiguous plots: neutral by default, counted by kAllPlots, ignored by kVotes; no-candidate
  // plots count in the default and kAllPlots, not in the paper's kVotes.
  for (TmpDenominator d : {TmpDenominator::kVotes, TmpDenominator::kVotesAndNoCandidate,
                           TmpDenominator::kAllPlots}) {
    TmpConfig c = cfg;
    c.denominator = d;
    TrackMatchWindow x(c);
    for (int i = 0; i < 10; ++i) x.add(i, vote_for(7));
    for (int i = 10; i < 13; ++i) x.add(i, mixed());
    x.add(13, none());
    const int expect = d == TmpDenominator::kVotes ? 10
                       : d == TmpDenominator::kVotesAndNoCandidate ? 11 : 14;
    EXPECT_EQ(x.denominator(), expect);
    EXPECT_EQ(x.ambiguous(), 3);
    EXPECT_EQ(x.no_candidate(), 1);
    EXPECT_EQ(x.meets(7), d != TmpDenominator::kAllPlots);  // 100 %, 91 %, 71 %
  }
}

TEST(TrackMatchWindow, SlidesAndStaysBounded) {
  TmpConfig cfg;
  cfg.window_s = 40.0;
  cfg.max_plots = 8;
  TrackMatchWindow w(cfg);
  for (int i = 0; i < 10; ++i) w.add(4.0 * i, vote_for(1));  // 0..36 s
  EXPECT_EQ(w.plots(), 8);  // capacity 8 although 10 are within 40 s
  for (int i = 10; i < 20; ++i) w.add(4.0 * i, vote_for(2));
  EXPECT_EQ(w.votes(1), 0);
  EXPECT_EQ(w.votes(2), 8);
  // Window by time: after a 100 s silence everything older than 40 s leaves.
  w.add(176.0, none());
  EXPECT_EQ(w.plots(), 1);
  EXPECT_EQ(w.total_votes(), 0);
  EXPECT_FALSE(w.best());
  // An entry exactly window_s old has left the window (window is (t - W, t]).
  TrackMatchWindow e(cfg);
  e.add(0.0, vote_for(3));
  e.add(40.0, vote_for(4));
  EXPECT_EQ(e.votes(3), 0);
  EXPECT_EQ(e.plots(), 1);
}

TEST(TrackMatchWindow, BestBreaksTiesTowardsTheCurrentFlight) {
  TrackMatchWindow w;
  w.add(0, vote_for(5));
  w.add(1, vote_for(9));
  EXPECT_EQ(w.best()->icao24, 5u);  // lowest address
  EXPECT_EQ(w.best(9u)->icao24, 9u);
  w.add(2, vote_for(9));
  EXPECT_EQ(w.best(5u)->icao24, 9u);
  EXPECT_EQ(w.best()->votes, 2);
  EXPECT_NEAR(w.best()->tmp, 2.0 / 3.0, 1e-15);
}

TEST(Vote, OneFlightInTheGateIsAVote) {
  auto g = segment(0x11, {50000, 20000, 9000}, {230, 0, 0});
  const Vote v = vote(Eigen::Vector3d(50300, 19800, 9300), g, {});
  EXPECT_EQ(v.kind, VoteKind::kVote);
  EXPECT_EQ(v.icao24, 0x11u);
  EXPECT_EQ(v.flights_in_gate, 1);
  std::vector<AdsbPoint> empty;
  EXPECT_EQ(vote(Eigen::Vector3d::Zero(), empty, {}).kind, VoteKind::kNoCandidate);
}

TEST(Vote, SeparatedFlightsVoteForTheNearOneWhateverTheOrder) {
  // Two parallel flights 2.5 km apart; the radar point is 400 m off flight A.
  auto g = segment(0xa, {50000, 20000, 9000}, {230, 0, 0});
  auto gb = segment(0xb, {50000, 22500, 9000}, {230, 0, 0});
  g.insert(g.end(), gb.begin(), gb.end());
  std::mt19937 rng(1);
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(g.begin(), g.end(), rng);
    const Vote v = vote(Eigen::Vector3d(50200, 20350, 9300), g, {});
    EXPECT_EQ(v.kind, VoteKind::kVote);
    EXPECT_EQ(v.icao24, 0xau);
    EXPECT_EQ(v.flights_in_gate, 2);
    const Vote w = vote(Eigen::Vector3d(49900, 22200, 8800), g, {});
    EXPECT_EQ(w.icao24, 0xbu);
  }
}

TEST(Vote, CrossingFlightsAtTheCrossingAreAmbiguous) {
  // Flight A east-bound and flight B north-bound both at the crossing point at the radar time:
  // the two ADS-B segments form an X; no 2-partition of an X separates the flights, so the
  // radar point's cluster mixes them and no vote is cast.
  auto g = segment(0xa, {60000, 30000, 9000}, {230, 0, 0});
  auto gb = segment(0xb, {60000, 30000, 9000}, {0, 230, 0});
  g.insert(g.end(), gb.begin(), gb.end());
  const Vote v = vote(Eigen::Vector3d(60150, 29900, 9200), g, {});
  EXPECT_EQ(v.kind, VoteKind::kAmbiguous);
  // A point far from both, with a third far flight alone in its own cluster: its cluster is
  // either one of the flights (vote) or holds no ADS-B (no candidate) — never two flights.
  auto gc = segment(0xc, {90000, 30000, 9000}, {0, 230, 0});
  g.insert(g.end(), gc.begin(), gc.end());
  const Vote w = vote(Eigen::Vector3d(90100, 30100, 9100), g, {});
  EXPECT_EQ(w.kind, VoteKind::kVote);
  EXPECT_EQ(w.icao24, 0xcu);
}
