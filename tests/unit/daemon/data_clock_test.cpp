// The data clock cannot be poisoned by one source: a median over sources of each source's
// median of its last samples.
#include "data_clock.hpp"

#include <gtest/gtest.h>

namespace radreg {
namespace {

TEST(DataClock, FollowsHonestSourcesAndIgnoresAFarFutureReport) {
  DataClock c;
  EXPECT_FALSE(c.ready());
  const double t0 = 1.5e9;
  for (int k = 0; k < 100; ++k) {
    c.note(DataClock::radar_source(1), t0 + k);
    for (std::uint32_t f = 0; f < 10; ++f) c.note(DataClock::adsb_source(0xa00000 + f), t0 + k + 0.1 * f);
    if (k == 50) c.note(DataClock::adsb_source(0xbad000), 1e12);  // one report stamped 1e12
  }
  ASSERT_TRUE(c.ready());
  EXPECT_NEAR(c.now(), t0 + 99, 3.0);  // (each source's median of its last 5 lags 2 samples)
}

TEST(DataClock, APoisonedStartRecoversWhenTheHonestSourcesSpeak) {
  DataClock c;
  c.note(DataClock::adsb_source(0xbad000), 1e12);  // the very first sample lies
  EXPECT_EQ(c.now(), 1e12);
  const double t0 = 1.5e9;
  for (int k = 0; k < 5; ++k) {
    c.note(DataClock::radar_source(1), t0 + k);
    c.note(DataClock::adsb_source(0xa00001), t0 + k);
  }
  EXPECT_NEAR(c.now(), t0 + 4, 2.0);  // the liar is one source of three
}

TEST(DataClock, OneSourceWalkingForwardDoesNotMoveIt) {
  // a forged flight stepping 29 s ahead at every report (each within a 30 s window of the last)
  DataClock c;
  const double t0 = 1.5e9;
  double forged = t0;
  for (int k = 0; k < 200; ++k) {
    c.note(DataClock::radar_source(1), t0 + k);
    c.note(DataClock::radar_source(2), t0 + k);
    c.note(DataClock::adsb_source(0xbad000), forged += 29.0);
  }
  EXPECT_NEAR(c.now(), t0 + 199, 3.0);
  // and a radar whose own stream carries one absurd stamp keeps its time (median of its last 5)
  DataClock single;
  for (int k = 0; k < 10; ++k) single.note(DataClock::radar_source(1), t0 + k);
  single.note(DataClock::radar_source(1), 1e12);
  EXPECT_NEAR(single.now(), t0 + 9, 2.0);
}

TEST(DataClock, SourcesAreBoundedAndStaleOnesForgotten) {
  DataClock::Config cfg;
  cfg.max_sources = 64;
  DataClock c(cfg);
  const double t0 = 1.5e9;
  for (std::uint32_t f = 0; f < 10000; ++f) c.note(DataClock::adsb_source(f), t0 + 0.01 * f);
  EXPECT_LE(c.sources(), 64u);
  for (int k = 0; k < 2000; ++k) c.note(DataClock::radar_source(1), t0 + 1000.0 + k);
  // the ADS-B receiver died: the flights fall silent while the radar goes on; they stop
  // counting, then are forgotten, and the clock is the radar's (never stuck on the dead feed)
  EXPECT_EQ(c.sources(), 1u);
  EXPECT_NEAR(c.now(), t0 + 2999, 3.0);
}

}  // namespace
}  // namespace radreg
