// ADS-B integrity: the report checks (NACp/NIC gates, jumps, climbs, time going backwards,
// duplicate addresses) and the per-flight consistency test against the radar, on synthetic pairs.
#include <gtest/gtest.h>

#include <algorithm>

#include "geo/frames.hpp"
#include "registration/adsb_integrity.hpp"
#include "synthetic.hpp"

namespace radreg {
namespace {

synth::Data healthy(std::size_t tracks, std::size_t points, std::uint64_t seed) {
  synth::Config c;
  c.tracks = tracks;
  c.points = points;
  c.seed = seed;
  c.model = synth::ErrorModel::kPolar;
  c.polar = {-35.0, 1.0002, -0.12, 0.08, 0.0};
  c.range_sigma_m = 30.0;
  c.azimuth_sigma_deg = 0.06;
  c.elevation_sigma_deg = 0.12;
  return synth::make(c);
}

const ResidualScale kScale{30.0, 0.06, 0.12};

std::vector<Icao24> flagged(const ConsistencyReport& r) {
  std::vector<Icao24> out;
  for (const auto& f : r.flights)
    if (f.reason != IntegrityReason::kNone) out.push_back(f.icao24);
  return out;
}

Icao24 nth_flight(const std::vector<MatchedPair>& pairs, std::size_t n) {
  std::vector<Icao24> ids;
  for (const auto& p : pairs) ids.push_back(p.icao24);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids.at(n);
}

TEST(AdsbConsistency, HealthyFlightsAreNotExcludedOverManySeeds) {
  std::size_t flights = 0, excluded = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const synth::Data d = healthy(31, 150, seed);
    const ConsistencyReport r = flight_consistency(d.pairs, d.truth, kScale, {});
    flights += r.tested;
    excluded += flagged(r).size();
  }
  EXPECT_GT(flights, 500u);
  EXPECT_EQ(excluded, 0u) << "healthy flights excluded out of " << flights;
}

TEST(AdsbConsistency, OffsetFlightAmongThirtyHealthyIsExcluded) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    synth::Data d = healthy(31, 150, seed);
    const Icao24 bad = nth_flight(d.pairs, 7);
    for (auto& p : d.pairs)
      if (p.icao24 == bad) p.adsb_enu_m += Vec3(400.0, -250.0, 0.0);  // a displaced GNSS position
    const ConsistencyReport r = flight_consistency(d.pairs, d.truth, kScale, {});
    EXPECT_EQ(flagged(r), std::vector<Icao24>{bad}) << "seed " << seed;
    const auto it = std::find_if(r.flights.begin(), r.flights.end(), [&](const auto& f) { return f.icao24 == bad; });
    ASSERT_NE(it, r.flights.end());
    EXPECT_EQ(it->reason, IntegrityReason::kMeanResidual);
  }
}

TEST(AdsbConsistency, HeightErrorAndNoisyFlightAreExcludedWithTheirReason) {
  synth::Data d = healthy(31, 150, 3);
  const Icao24 baro = nth_flight(d.pairs, 2), noisy = nth_flight(d.pairs, 11);
  Rng rng(99, "noisy");
  for (auto& p : d.pairs) {
    if (p.icao24 == baro) p.adsb_enu_m.z() -= 150.0;  // pressure altitude as geometric height
    if (p.icao24 == noisy) p.adsb_enu_m += Vec3(150.0 * rng.normal(), 150.0 * rng.normal(), 0.0);
  }
  const ConsistencyReport r = flight_consistency(d.pairs, d.truth, kScale, {});
  for (const auto& f : r.flights) {
    const IntegrityReason expected = f.icao24 == baro    ? IntegrityReason::kMeanResidual
                                     : f.icao24 == noisy ? IntegrityReason::kSpread
                                                         : IntegrityReason::kNone;
    EXPECT_EQ(f.reason, expected) << f.icao24;
  }
}

TEST(AdsbConsistency, FlightWithFewPairsIsNotExcludedOnNoise) {
  // a flight with few pairs: its mean is noisy, which the test allows for (σ²/n) — and under
  // min_pairs it is not tested at all
  std::size_t excluded = 0, tested = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    synth::Data d = healthy(31, 150, seed);
    const Icao24 few = nth_flight(d.pairs, 5), fewer = nth_flight(d.pairs, 6);
    std::size_t kept_few = 0, kept_fewer = 0;
    std::erase_if(d.pairs, [&](const MatchedPair& p) {
      if (p.icao24 == few) return ++kept_few > 25;
      if (p.icao24 == fewer) return ++kept_fewer > 8;
      return false;
    });
    const ConsistencyReport r = flight_consistency(d.pairs, d.truth, kScale, {});
    for (const auto& f : r.flights) {
      if (f.icao24 == fewer) {
        EXPECT_FALSE(f.tested);
      }
      if (f.icao24 == few) {
        tested += f.tested ? 1 : 0;
        excluded += f.reason != IntegrityReason::kNone ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(tested, 20u);
  EXPECT_EQ(excluded, 0u);
}

TEST(AdsbConsistency, NoTestWithoutEnoughFlights) {
  synth::Data d = healthy(4, 150, 1);
  for (auto& p : d.pairs) p.adsb_enu_m += Vec3(400.0, 0.0, 0.0) * (p.icao24 % 2);
  const ConsistencyReport r = flight_consistency(d.pairs, d.truth, kScale, {});
  EXPECT_EQ(r.tested, 0u);
  EXPECT_TRUE(flagged(r).empty());
}

AdsbReport report_at(Icao24 icao, Time t, double east_m, double north_m, double height_m, int nacp = 9, int nic = 8) {
  static const RadarFrame frame(Geodetic{47.26, 8.9, 900.0});
  AdsbReport r;
  r.icao24 = icao;
  r.time = t;
  r.position = frame.enu_to_geodetic(Vec3(east_m, north_m, 0.0));
  r.position.height_m = height_m;
  r.nacp = static_cast<std::uint8_t>(nacp);
  r.nic = static_cast<std::uint8_t>(nic);
  return r;
}

TEST(AdsbReportMonitor, PlausibleFlightIsNotFlagged) {
  AdsbReportMonitor m;
  for (int k = 0; k < 600; ++k)
    EXPECT_EQ(m.add(report_at(1, 1000.0 + k, 230.0 * k, 0.0, 10000.0 + 10.0 * k)), IntegrityReason::kNone);
  EXPECT_EQ(m.flagged_since(1, 0.0), IntegrityReason::kNone);
}

TEST(AdsbReportMonitor, QualityGates) {
  AdsbReportMonitor m;
  EXPECT_EQ(m.add(report_at(1, 1000.0, 0, 0, 9000, 6)), IntegrityReason::kNacp);  // EPU < 556 m: below 7
  EXPECT_EQ(m.add(report_at(2, 1000.0, 0, 0, 9000, 7)), IntegrityReason::kNone);
  EXPECT_EQ(m.add(report_at(3, 1000.0, 0, 0, 9000, 9, 4)), IntegrityReason::kNic);
  EXPECT_EQ(m.add(report_at(4, 1000.0, 0, 0, 9000, 0, 0)), IntegrityReason::kNone);  // not sent: accepted
  AdsbIntegrityConfig strict;
  strict.accept_unknown_quality = false;
  AdsbReportMonitor s(strict);
  EXPECT_EQ(s.add(report_at(4, 1000.0, 0, 0, 9000, 0, 0)), IntegrityReason::kNacp);
  // the flag lasts as long as the window it happened in
  EXPECT_EQ(m.flagged_since(1, 900.0), IntegrityReason::kNacp);
  EXPECT_EQ(m.flagged_since(1, 1001.0), IntegrityReason::kNone);
}

TEST(AdsbReportMonitor, JumpClimbAndTimeBackwards) {
  AdsbReportMonitor m;
  EXPECT_EQ(m.add(report_at(1, 1000.0, 0, 0, 9000)), IntegrityReason::kNone);
  EXPECT_EQ(m.add(report_at(1, 1001.0, 230, 0, 9000)), IntegrityReason::kNone);
  EXPECT_EQ(m.add(report_at(1, 1002.0, 3460, 2000, 9000)), IntegrityReason::kJump);
  AdsbReportMonitor c;
  EXPECT_EQ(c.add(report_at(2, 1000.0, 0, 0, 9000)), IntegrityReason::kNone);
  EXPECT_EQ(c.add(report_at(2, 1002.0, 460, 0, 9400)), IntegrityReason::kClimb);  // 200 m/s up
  AdsbReportMonitor b;
  EXPECT_EQ(b.add(report_at(3, 1000.0, 0, 0, 9000)), IntegrityReason::kNone);
  EXPECT_EQ(b.add(report_at(3, 999.0, -230, 0, 9000)), IntegrityReason::kTimeBackwards);
}

TEST(AdsbReportMonitor, TwoAircraftUnderOneAddressAreADuplicate) {
  AdsbReportMonitor m;
  std::size_t dup = 0;
  for (int k = 0; k < 20; ++k) {
    // one aircraft's reports continue its own track, the other's come back to where the first was
    dup += m.add(report_at(7, 1000.0 + k, 230.0 * k, 0, 9000)) == IntegrityReason::kDuplicate;
    dup += m.add(report_at(7, 1000.5 + k, 50000.0 - 200.0 * k, 30000.0, 11000)) == IntegrityReason::kDuplicate;
  }
  EXPECT_GT(dup, 15u);
  EXPECT_NE(m.flagged_since(7, 1000.0), IntegrityReason::kNone);
}

}  // namespace
}  // namespace radreg
