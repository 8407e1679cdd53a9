// FilteredTrack -> CAT062 system tracks (lib/asterix/track_out.hpp): the system track numbers,
// the velocity at the target, the record's items, and every record the encoder emits for a set
// of tracks read back by tshark with the values meant.
#include <cmath>
#include <set>

#include "asterix/encoder.hpp"
#include "asterix/track_out.hpp"
#include "geo/frames.hpp"
#include "tshark_util.hpp"

using namespace radreg;
using namespace radreg::asterix;

namespace {

const Geodetic kSite{43.38, -3.58, 700.0};

/// A track of the radar at kSite, at `enu` with velocity `vel` (radar ENU).
FilteredTrack track_at(SensorId s, TrackNumber n, Time t, const Vec3& enu, const Vec3& vel) {
  const RadarFrame f(kSite);
  FilteredTrack x;
  x.sensor = s;
  x.track_number = n;
  x.time = t;
  x.enu_m = enu;
  x.vel_enu_mps = vel;
  x.position = f.enu_to_geodetic(enu);
  x.polar = enu_to_polar(enu);
  return x;
}

/// The velocity at the target by finite difference through geodetic coordinates: where the
/// track is one second later, seen in the target's own ENU frame (independent of the rotation).
Eigen::Vector2d velocity_by_difference(const FilteredTrack& t) {
  const RadarFrame site(kSite), here(t.position);
  const Vec3 d = here.geodetic_to_enu(site.enu_to_geodetic(t.enu_m + 0.01 * t.vel_enu_mps)) / 0.01;
  return {d.x(), d.y()};
}

}  // namespace

TEST(TrackOut, SystemTrackNumbersAreStablePerTrackDistinctAndReleasedAfterSilence) {
  SystemTrackNumbers numbers(60.0);
  FilteredTrack a = track_at(1, 17, 1000.0, {1e4, 2e4, 5e3}, {100, 0, 0});
  FilteredTrack b = a, c = a, d = a;
  b.sensor = 2;                      // same radar number, other radar
  c.track_number = 0x80000005u;      // radreg's own number (beyond 16 bits)
  d.number_owner = NumberOwner::kRadreg;  // same number, radreg's
  std::set<std::uint16_t> seen;
  for (const FilteredTrack* t : {&a, &b, &c, &d}) {
    const auto n = numbers.assign(*t);
    ASSERT_TRUE(n);
    EXPECT_TRUE(n->first);
    EXPECT_GT(n->number, 0);
    EXPECT_EQ(n->started, 1000.0);
    seen.insert(n->number);
  }
  EXPECT_EQ(seen.size(), 4u);
  EXPECT_EQ(numbers.live(), 4u);
  // later updates keep the number, and the start
  a.time = 1030.0;
  const auto again = numbers.assign(a);
  ASSERT_TRUE(again);
  EXPECT_FALSE(again->first);
  EXPECT_EQ(again->started, 1000.0);
  EXPECT_EQ(again->number, *seen.begin());
  // 60 s after their last update, b, c and d are released; a (updated at 1030) is not yet
  FilteredTrack e = a;
  e.track_number = 99;
  e.time = 1075.0;
  const auto ne = numbers.assign(e);
  ASSERT_TRUE(ne);
  EXPECT_EQ(numbers.live(), 2u);
  EXPECT_FALSE(seen.count(ne->number)) << "a released number comes back last, not first";
  b.time = 1076.0;
  const auto nb = numbers.assign(b);
  ASSERT_TRUE(nb);
  EXPECT_TRUE(nb->first) << "a track silent beyond the release time starts a new system track";
}

TEST(TrackOut, AllSixtyFiveThousandNumbersInUseIsRefusedNotWrapped) {
  SystemTrackNumbers numbers(1e9);
  FilteredTrack t = track_at(1, 0, 0.0, {1e4, 0, 0}, {0, 0, 0});
  std::set<std::uint16_t> all;
  for (TrackNumber n = 0; n < 65535; ++n) {
    t.track_number = n;
    const auto a = numbers.assign(t);
    ASSERT_TRUE(a) << n;
    all.insert(a->number);
  }
  EXPECT_EQ(all.size(), 65535u);
  EXPECT_EQ(*all.begin(), 1);
  t.track_number = 70000;
  EXPECT_FALSE(numbers.assign(t));
}

TEST(TrackOut, VelocityIsRotatedIntoTheNorthAtTheTarget) {
  // 200 km east of the site the meridians converge by ~ dlon * sin(lat) = 1.7 deg
  for (const Vec3& enu : {Vec3{200e3, 0, 9e3}, Vec3{-150e3, 120e3, 11e3}, Vec3{3e3, -4e3, 1e3}}) {
    const FilteredTrack t = track_at(1, 1, 0.0, enu, {0.0, 250.0, 5.0});
    const Eigen::Vector2d v = velocity_at_target(t), want = velocity_by_difference(t);
    EXPECT_NEAR(v.x(), want.x(), 0.05) << enu.transpose();
    EXPECT_NEAR(v.y(), want.y(), 0.05) << enu.transpose();
  }
  const FilteredTrack east = track_at(1, 1, 0.0, {200e3, 0, 9e3}, {0.0, 250.0, 0.0});
  const Eigen::Vector2d v = velocity_at_target(east);
  const double turn_deg = std::atan2(v.x(), v.y()) * 180.0 / M_PI;  // heading at the target
  // the site's north, carried 200 km east, points east of the local north there (the meridians
  // converge towards the pole): a heading of ~ +1.7 deg
  EXPECT_GT(turn_deg, 1.5);
  EXPECT_LT(turn_deg, 2.0);
  EXPECT_NEAR(v.norm(), 250.0, 0.5);
}

TEST(TrackOut, RecordCarriesTheDocumentedItems) {
  TrackOutConfig cfg;
  cfg.sdps = DataSourceId{25, 100};
  cfg.service_id = 7;
  FilteredTrack t = track_at(1, 42, 1'300'000'000.0 + 0.3, {5e4, 6e4, 1e4}, {-120, 80, 0});
  const SystemTrackNumbers::Assigned first{321, true, t.time};
  cat062::Record r = to_cat062(t, cfg, first);
  EXPECT_EQ(r.data_source, cfg.sdps);
  EXPECT_EQ(r.service_id, 7);
  EXPECT_EQ(r.track_number, 321);
  // 1 300 000 000 s is 13:06:40 UTC (86400 * 15046 = 1 299 974 400)
  ASSERT_TRUE(r.time_of_track_s);
  EXPECT_NEAR(*r.time_of_track_s, 25600.3, 1.0 / 256);
  EXPECT_EQ(std::fmod(*r.time_of_track_s * 128.0, 1.0), 0.0) << "rounded to the LSB";
  EXPECT_EQ(r.position->lat_deg, t.position.lat_deg);
  EXPECT_EQ(r.position->lon_deg, t.position.lon_deg);
  EXPECT_FALSE(r.aircraft) << "no address known: no I380";
  ASSERT_TRUE(r.status);
  EXPECT_TRUE(r.status->mon);
  EXPECT_FALSE(r.status->cnf);
  EXPECT_TRUE(r.status->tsb);
  EXPECT_EQ(r.update_ages->track_s, 0.0);
  // a later update: TSB off, the track's age
  t.time += 70.0;
  r = to_cat062(t, cfg, {321, false, t.time - 12.3});
  EXPECT_FALSE(r.status->tsb);
  EXPECT_EQ(r.update_ages->track_s, 12.25);
  EXPECT_EQ(to_cat062(t, cfg, {321, false, t.time - 600.0}).update_ages->track_s, 63.75) << "63.75 s: or more";
  // the Mode S address of the plots, unless an ADS-B flight is associated
  t.has_address = true;
  t.address = 0x3C6586;
  EXPECT_EQ(to_cat062(t, cfg, first).aircraft->address, 0x3C6586u);
  t.associated = true;
  t.icao24 = 0x4B1815;
  EXPECT_EQ(to_cat062(t, cfg, first).aircraft->address, 0x4B1815u);
  // a state just before midnight rounds into the next day's 0, never to 86400
  t.time = 86400.0 * 15046 - 0.001;
  EXPECT_EQ(*to_cat062(t, cfg, first).time_of_track_s, 0.0);
}

// ---- the encoder's output in tshark ------------------------------------------------------

namespace {

/// A set of tracks over the coverage: several radars, both owners, with and without addresses,
/// radreg's own 32-bit numbers, velocities in every direction.
std::vector<FilteredTrack> track_set() {
  std::vector<FilteredTrack> out;
  int k = 0;
  for (double az = 5.0; az < 360.0; az += 37.0)
    for (double range : {3e3, 80e3, 240e3}) {
      const double a = az * M_PI / 180.0;
      const Vec3 enu{range * std::sin(a), range * std::cos(a), 500.0 + range * 0.04};
      const double h = (az * 3.0 + range / 1e3) * M_PI / 180.0;
      const double speed = 40.0 + static_cast<double>(k % 7) * 45.0;
      FilteredTrack t = track_at(1 + static_cast<SensorId>(k % 3), k % 4 == 0 ? 0x80000000u + static_cast<TrackNumber>(k) : 100u + static_cast<TrackNumber>(k),
                                 1'600'000'000.0 + 0.37 * k, enu, {speed * std::sin(h), speed * std::cos(h), 3.0});
      t.number_owner = k % 4 == 0 ? NumberOwner::kRadreg : NumberOwner::kRadar;
      t.has_address = k % 3 != 0;
      t.address = 0x400000u + static_cast<Icao24>(k);
      t.associated = k % 5 == 0;
      t.icao24 = 0xA00000u + static_cast<Icao24>(k);
      out.push_back(t);
      ++k;
    }
  return out;
}

double field(const tshark::TsRecord& r, const std::string& name) {
  const std::string* s = r.first(name);
  EXPECT_TRUE(s) << "tshark shows no " << name;
  if (!s) return std::nan("");
  return s->rfind("0x", 0) == 0 ? static_cast<double>(std::strtoull(s->c_str(), nullptr, 16)) : std::strtod(s->c_str(), nullptr);
}

}  // namespace

TEST(TrackOutTshark, EveryRecordDecodesWithTheValuesMeant) {
  REQUIRE_TSHARK();
  TrackOutConfig cfg;
  cfg.sdps = DataSourceId{25, 100};
  cfg.service_id = 3;
  SystemTrackNumbers numbers;
  const std::vector<FilteredTrack> tracks = track_set();
  std::vector<tshark::Bytes> datagrams;
  std::vector<std::uint16_t> assigned;
  for (const FilteredTrack& t : tracks) {
    const auto n = numbers.assign(t);
    ASSERT_TRUE(n);
    assigned.push_back(n->number);
    const cat062::Record r = to_cat062(t, cfg, *n);
    std::vector<std::uint8_t> block;
    ASSERT_FALSE(encode_block<cat062::Record>({&r, 1}, block));
    datagrams.push_back(block);
  }
  // every record radreg decodes is one tshark finds, with the same items and element values
  const tshark::Stats st = tshark::validate_datagrams("track_out", datagrams);
  tshark::expect_agreement(st, tracks.size());
  // and those values are the tracks' (each field read from tshark's own output)
  const tshark::Pdml ts = tshark::read_datagrams_with_tshark("track_out", datagrams);
  ASSERT_EQ(ts.records.size(), tracks.size());
  constexpr double kLatLsb = 180.0 / 33554432.0;
  std::size_t i = 0;
  for (const auto& [key, rec] : ts.records) {
    const FilteredTrack& t = tracks[key.first];
    ASSERT_EQ(key.first, i++);
    EXPECT_EQ(rec.category, 62);
    EXPECT_EQ(field(rec, "062_010_SAC"), 25);
    EXPECT_EQ(field(rec, "062_010_SIC"), 100);
    EXPECT_NEAR(field(rec, "062_105_LAT"), t.position.lat_deg, kLatLsb / 2 + 1e-9);
    EXPECT_NEAR(field(rec, "062_105_LON"), t.position.lon_deg, kLatLsb / 2 + 1e-9);
    const Eigen::Vector2d v = velocity_by_difference(t);
    EXPECT_NEAR(field(rec, "062_185_VX"), v.x(), 0.125 + 0.05);
    EXPECT_NEAR(field(rec, "062_185_VY"), v.y(), 0.125 + 0.05);
    EXPECT_EQ(field(rec, "062_040_VALUE"), assigned[key.first]);
    EXPECT_NEAR(field(rec, "062_070_VALUE"), std::fmod(t.time, 86400.0), 1.0 / 256 + 1e-9);
    if (t.associated || t.has_address)
      EXPECT_EQ(field(rec, "062_380_ADR_VALUE"), t.associated ? t.icao24 : t.address);
    else
      EXPECT_FALSE(rec.items.count("062_380"));
    EXPECT_EQ(field(rec, "062_080_MON"), 1);
  }
}
