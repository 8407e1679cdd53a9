#include "validate.hpp"

#include <gtest/gtest.h>

#include <limits>

using namespace radreg;

namespace {
RadarPlot good_plot() {
  RadarPlot p;
  p.sensor = 1;
  p.has_track_number = true;
  p.track_number = 5;
  p.time = 1000.0;
  p.polar = {80000.0, 45.0, 2.0};
  return p;
}
const TimeWindow kWin{1000.0, 30.0, 600.0};
}  // namespace

TEST(Validate, AcceptsAGoodPlot) { EXPECT_EQ(check_plot(good_plot(), kWin, 5e5), Reject::kNone); }

TEST(Validate, RejectsEachBadPlotFieldWithItsReason) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto with = [](auto f) { RadarPlot p = good_plot(); f(p); return check_plot(p, kWin, 5e5); };
  EXPECT_EQ(with([&](RadarPlot& p) { p.polar.range_m = nan; }), Reject::kNonFinite);
  EXPECT_EQ(with([&](RadarPlot& p) { p.polar.azimuth_deg = inf; }), Reject::kNonFinite);
  EXPECT_EQ(with([&](RadarPlot& p) { p.time = nan; }), Reject::kNonFinite);
  EXPECT_EQ(with([&](RadarPlot& p) { p.has_mode_c = true; p.mode_c_height_m = nan; }), Reject::kNonFinite);
  EXPECT_EQ(with([](RadarPlot& p) { p.polar.range_m = -1.0; }), Reject::kRange);
  EXPECT_EQ(with([](RadarPlot& p) { p.polar.range_m = 0.0; }), Reject::kRange);
  EXPECT_EQ(with([](RadarPlot& p) { p.polar.range_m = 6e5; }), Reject::kRange);
  EXPECT_EQ(with([](RadarPlot& p) { p.polar.azimuth_deg = 360.0; }), Reject::kAzimuth);
  EXPECT_EQ(with([](RadarPlot& p) { p.polar.azimuth_deg = -0.1; }), Reject::kAzimuth);
  EXPECT_EQ(with([](RadarPlot& p) { p.polar.azimuth_deg = 359.999; }), Reject::kNone);
  EXPECT_EQ(with([](RadarPlot& p) { p.polar.elevation_deg = 91.0; }), Reject::kElevation);
  EXPECT_EQ(with([](RadarPlot& p) { p.polar.elevation_deg = -90.0; }), Reject::kElevation);  // 50 km underground
  EXPECT_EQ(with([](RadarPlot& p) { p.polar.elevation_deg = -0.5; }), Reject::kNone);  // below a hilltop radar's horizon
  EXPECT_EQ(with([](RadarPlot& p) { p.elevation_source = static_cast<ElevationSource>(3); }), Reject::kField);
  EXPECT_EQ(with([](RadarPlot& p) { p.has_address = true; p.address = 0x1000000; }), Reject::kAddress);
  EXPECT_EQ(with([](RadarPlot& p) { p.has_address = true; p.address = 0xFFFFFF; }), Reject::kNone);
  EXPECT_EQ(with([](RadarPlot& p) { p.address = 0x1000000; }), Reject::kNone);  // no address: the field means nothing
  EXPECT_EQ(with([](RadarPlot& p) { p.has_mode_c = true; p.mode_c_height_m = 1e12; }), Reject::kModeC);
  EXPECT_EQ(with([](RadarPlot& p) { p.has_mode_c = true; p.mode_c_height_m = -400.0; }), Reject::kModeC);
  EXPECT_EQ(with([](RadarPlot& p) { p.has_mode_c = true; p.mode_c_height_m = 38000.0; }), Reject::kNone);
  EXPECT_EQ(with([](RadarPlot& p) { p.time = 1031.0; }), Reject::kTimeFuture);
  EXPECT_EQ(with([](RadarPlot& p) { p.time = 1029.0; }), Reject::kNone);
  EXPECT_EQ(with([](RadarPlot& p) { p.time = 399.0; }), Reject::kTimePast);
}

TEST(Validate, AdsbReports) {
  AdsbReport a;
  a.time = 1000.0;
  a.position = {47.0, 8.0, 10000.0};
  EXPECT_EQ(check_adsb(a, kWin), Reject::kNone);
  AdsbReport b = a;
  b.position.lat_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(check_adsb(b, kWin), Reject::kNonFinite);
  b = a;
  b.position.lat_deg = 91;
  EXPECT_EQ(check_adsb(b, kWin), Reject::kPosition);
  b = a;
  b.position.height_m = 1e6;
  EXPECT_EQ(check_adsb(b, kWin), Reject::kPosition);
  b = a;
  b.time = 5000.0;
  EXPECT_EQ(check_adsb(b, kWin), Reject::kTimeFuture);
  const double inf = std::numeric_limits<double>::infinity();
  auto with = [&](auto f) { AdsbReport r = a; f(r); return check_adsb(r, kWin); };
  EXPECT_EQ(with([](AdsbReport& r) { r.icao24 = 0x1000000; }), Reject::kAddress);
  EXPECT_EQ(with([](AdsbReport& r) { r.icao24 = 0xFFFFFF; }), Reject::kNone);
  EXPECT_EQ(with([&](AdsbReport& r) { r.vel_east_mps = inf; }), Reject::kNonFinite);
  EXPECT_EQ(with([&](AdsbReport& r) { r.vel_up_mps = -inf; }), Reject::kNonFinite);
  EXPECT_EQ(with([&](AdsbReport& r) { r.baro_height_m = inf; }), Reject::kNonFinite);
  EXPECT_EQ(with([](AdsbReport& r) { r.baro_height_m = 1e12; }), Reject::kPosition);
  EXPECT_EQ(with([](AdsbReport& r) { r.vel_east_mps = 250.0; r.vel_north_mps = 10.0; r.vel_up_mps = -5.0; }), Reject::kNone);
  EXPECT_EQ(with([](AdsbReport& r) { r.vel_east_mps = 2000.0; r.vel_north_mps = 0.0; }), Reject::kVelocity);
  EXPECT_EQ(with([](AdsbReport& r) { r.vel_up_mps = 400.0; }), Reject::kVelocity);
  EXPECT_EQ(with([](AdsbReport& r) { r.nacp = 255; }), Reject::kIntegrity);
  EXPECT_EQ(with([](AdsbReport& r) { r.nic = 12; }), Reject::kIntegrity);
  EXPECT_EQ(with([](AdsbReport& r) { r.nacp = 11; r.nic = 11; }), Reject::kNone);
}

TEST(Validate, EveryReasonHasAName) {
  for (int r = 0; r < static_cast<int>(Reject::kCount); ++r)
    EXPECT_NE(reject_name(static_cast<Reject>(r)), "?") << r;
}
