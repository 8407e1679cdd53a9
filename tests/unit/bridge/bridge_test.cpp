// The ASTERIX bridge's rules (tools/asterix/bridge.hpp) without DDS: recordings and encoded
// records through Bridge::process, every record accounted for, the samples' values checked.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "asterix/bridge.hpp"
#include "asterix/encoder.hpp"
#include "asterix/recording.hpp"
#include "asterix/replay.hpp"

using namespace radreg;
namespace ax = radreg::asterix;

namespace {

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(f), {});
}

const std::string kData = std::string(RADREG_TEST_DATA) + "/asterix/";
const std::string kShared48min = std::string(RADREG_SHARED) + "/data/asterix/spain_sac20_cat001_cat002_48min.gps";
const char* kDate = "2011-03-15";  // the Spanish recordings have no date: any will do

/// One radar. The site of the Spanish CAT001/CAT002 recording (SAC 20 / SIC 130) is not known:
/// this one is invented (inland Spain, 700 m), so elevations from Mode C are only plausible.
bridge::BridgeConfig config(std::uint8_t sac, std::uint8_t sic, Geodetic site) {
  bridge::BridgeConfig c;
  bridge::BridgeRadar r;
  r.sac = sac;
  r.sic = sic;
  r.id = 7;
  r.name = "test radar";
  r.site = site;
  c.radars.push_back(r);
  return c;
}
const Geodetic kInventedSpanishSite{40.45, -3.70, 700.0};

/// A bridge of one radar collecting what it publishes.
struct Harness {
  std::ostringstream log;
  bridge::Bridge br;
  std::vector<RadarPlot> plots;
  Harness(const bridge::BridgeConfig& cfg, std::optional<Time> date) : br(cfg, date, log) {
    br.set_sinks([this](const RadarPlot& p) { plots.push_back(p); },
                 [](const AdsbReport&) { ADD_FAILURE() << "no ADS-B expected"; });
  }
};

std::uint64_t sum_with_prefix(const bridge::Counters& c, const std::string& prefix) {
  std::uint64_t n = 0;
  for (const auto& [k, v] : c)
    if (k.rfind(prefix, 0) == 0) n += v;
  return n;
}

struct Replay {
  std::vector<RadarPlot> plots;
  std::vector<double> recording_times;  // per plot: its block's recording time (absolute)
  std::size_t blocks = 0, cat001_records = 0, cat002_records = 0;  // as decoded independently
  bridge::Counters counters;
  nlohmann::json stats;
};

/// Replays a .gps recording block by block, each with its trailer's recording time, as
/// radreg-asterix does (bridge::gps_units).
Replay replay_gps(const std::string& path) {
  Replay out;
  const auto file = read_file(path);
  const ax::BlockRecording rec = ax::parse_gps(file);
  EXPECT_FALSE(rec.error);
  std::ostringstream log;
  const auto day = bridge::parse_date(kDate);
  bridge::Bridge br(config(20, 130, kInventedSpanishSite), day, log);
  double recorded = kNaN;
  br.set_sinks(
      [&](const RadarPlot& p) {
        out.plots.push_back(p);
        out.recording_times.push_back(recorded);
      },
      [](const AdsbReport&) { ADD_FAILURE() << "no ADS-B in this file"; });
  const std::vector<bridge::ReplayUnit> units = bridge::gps_units(rec);
  EXPECT_EQ(units.size(), rec.blocks.size());
  for (const auto& u : units) {
    const ax::DecodeResult d = ax::decode(u.bytes);
    for (const auto& r : d.records) (r.category == 1 ? out.cat001_records : out.cat002_records) += 1;
    ++out.blocks;
    recorded = *day + *u.reference.recording_tod_s;  // the recording does not cross midnight
    br.process(u.bytes, u.reference);
  }
  out.counters = br.counters();
  out.stats = nlohmann::json::parse(br.counters_json());
  return out;
}

}  // namespace

namespace {

/// The Spanish CAT001/CAT002 recording through the bridge (the 48-minute file, or its first 9
/// minutes): plots are CAT001 (truncated time of day, Mode C heights, no Mode S address), CAT002
/// are north markers.
void check_spain_replay(const std::string& path, bool full) {
  std::cout << "[ bridge   ] replaying " << path << "\n";
  const Replay r = replay_gps(path);
  const auto& c = r.counters;
  auto get = [&](const std::string& n) { return c.count(n) ? c.at(n) : 0; };
  // decoded = records in the file (counted by the lib independently; tshark agrees on them)
  EXPECT_EQ(r.cat001_records, full ? 30651u : 5255u);
  EXPECT_EQ(r.cat002_records, full ? 716u : 136u);
  EXPECT_EQ(r.blocks, full ? 27929u + 716u : 4697u + 136u);
  EXPECT_EQ(get("block.cat001") + get("block.cat002"), r.blocks);
  EXPECT_EQ(get("decode.error"), 0u);
  // every record accounted for: published, or dropped under one reason
  EXPECT_EQ(get("cat001.records"), r.cat001_records);
  EXPECT_EQ(get("cat001.published") + sum_with_prefix(c, "cat001.dropped."), get("cat001.records"));
  EXPECT_EQ(get("cat001.published"), r.plots.size());
  EXPECT_EQ(get("cat002.records"), r.cat002_records);
  EXPECT_EQ(get("cat002.north_marker.20/130"), r.cat002_records);  // this radar sends only north markers
  EXPECT_EQ(get("cat001.elevation.mode_c") + get("cat001.elevation.none"), r.plots.size());
  EXPECT_EQ(get("cat001.no_track_number"), r.plots.size());  // plots, not tracks
  // Every plot is published: real plots with a position and a time (none simulated or test)
  EXPECT_EQ(sum_with_prefix(c, "cat001.dropped."), 0u);
  EXPECT_GT(r.plots.size(), r.cat001_records * 99 / 100);

  // plausible values
  const RadarFrame frame(kInventedSpanishSite);
  double t_prev = -1e300, worst_step_back = 0, lag_min = 1e9, lag_max = -1e9, range_max = 0;
  std::size_t from_mode_c = 0, test_transponders = 0;
  for (std::size_t i = 0; i < r.plots.size(); ++i) {
    const RadarPlot& p = r.plots[i];
    EXPECT_EQ(p.sensor, 7u);
    EXPECT_FALSE(p.has_track_number);
    EXPECT_FALSE(p.has_address);  // CAT001 carries no Mode S address
    EXPECT_GT(p.polar.range_m, 0.0);
    EXPECT_LE(p.polar.range_m, 256 * 1852.0) << "beyond an en-route radar's reach";
    range_max = std::max(range_max, p.polar.range_m);
    EXPECT_GE(p.polar.azimuth_deg, 0.0);
    EXPECT_LT(p.polar.azimuth_deg, 360.0);
    if (p.elevation_source == ElevationSource::kFromModeC) {
      // the elevation puts the plot at its Mode C height (over the invented site: aircraft below
      // it, low near the radar, get negative elevations)
      ++from_mode_c;
      EXPECT_TRUE(p.has_mode_c);
      EXPECT_GT(p.polar.elevation_deg, -90.0);
      EXPECT_LT(p.polar.elevation_deg, 90.0);
      EXPECT_NEAR(frame.polar_to_geodetic(p.polar).height_m, p.mode_c_height_m, 1e-3);
    } else {
      EXPECT_EQ(p.elevation_source, ElevationSource::kNone);
      EXPECT_EQ(p.polar.elevation_deg, 0.0);
    }
    if (p.has_mode_c) {  // within the Mode C code's range (-1000 ft to 126750 ft, ICAO Annex 10)
      EXPECT_GT(p.mode_c_height_m, -1000.0 * 0.3048);
      EXPECT_LT(p.mode_c_height_m, 126750.0 * 0.3048);
    }
    // Two fixed test transponders (Mode 3/A 7777) answer once per scan, at 90.8 NM (FL719) and
    // 99.8 NM (FL557), azimuth 150.3 deg; their I020 has no TST flag, so they are published.
    if (p.has_mode_3a && p.mode_3a == 07777) {
      ++test_transponders;
      EXPECT_NEAR(p.polar.azimuth_deg, 150.35, 0.1);
    }
    // times: shortly before the block's recording time, and in file order (a plot may precede
    // the previous one by a few scan-sector moments, never by more than a second)
    lag_min = std::min(lag_min, r.recording_times[i] - p.time);
    lag_max = std::max(lag_max, r.recording_times[i] - p.time);
    worst_step_back = std::max(worst_step_back, t_prev - p.time);
    t_prev = std::max(t_prev, p.time);
  }
  EXPECT_GE(lag_min, 0.0);
  EXPECT_LT(lag_max, 1.0);
  EXPECT_LT(worst_step_back, 1.0);
  EXPECT_GT(from_mode_c, r.plots.size() * 9 / 10);
  EXPECT_GE(test_transponders, 2 * r.cat002_records * 9 / 10);  // nearly every scan sees both
  EXPECT_LE(test_transponders, 2 * r.cat002_records + 2);
  const double day = *bridge::parse_date(kDate);
  EXPECT_GE(r.plots.front().time, day + 66431.0);  // the recording's first time of day, 18:27:11
  EXPECT_LE(r.plots.back().time, day + (full ? 69302.0 : 66979.0));
  // one north marker per antenna revolution: the mean interval is the scan period
  const auto& scan = r.stats.at("scans").at("20/130");
  EXPECT_EQ(scan.at("north_markers").get<std::uint64_t>(), r.cat002_records);
  const double period = scan.at("mean_interval_s").get<double>();
  EXPECT_GT(period, 3.0);
  EXPECT_LT(period, 13.0);
  std::cout << "[ bridge   ] " << r.plots.size() << " plots of " << r.cat001_records << " CAT001 records, "
            << r.cat002_records << " north markers (scan period " << period << " s), " << from_mode_c
            << " elevations from Mode C, " << test_transponders << " test transponder replies, ranges up to " << range_max / 1852.0 << " NM, plot time " << lag_min
            << " to " << lag_max << " s before the recording time, worst step back " << worst_step_back << " s\n";
}

}  // namespace

TEST(Bridge, SpainCat001Cat002SliceEveryRecordAccountedFor) {
  check_spain_replay(kData + "spain_sac20_cat001_cat002_9min.gps", false);
}

TEST(Bridge, SpainCat001Cat002FullRecordingEveryRecordAccountedFor) {
  if (!std::ifstream(kShared48min).good()) GTEST_SKIP() << kShared48min << " not present";
  check_spain_replay(kShared48min, true);
}

TEST(Bridge, Cat048PlotsCarryElevationSourceAddressAndUntrackedPlots) {
  const Geodetic site{43.38, -3.58, 700.0};
  Harness h(config(20, 4, site), bridge::parse_date(kDate));
  auto& br = h.br;
  const auto& plots = h.plots;
  ax::cat048::Record r;
  r.data_source = ax::DataSourceId{20, 4};
  r.time_of_day_s = 28801.625;
  r.polar = ax::PolarPosition{100.0, 90.0};
  r.track_number = 46;
  r.aircraft_address = 0x3430D8;
  r.flight_level = ax::FlightLevel{false, false, 350.0};
  r.height_3d_ft = 34000.0;
  ax::cat048::Record mode_c = r, nothing = r, untracked = r;
  mode_c.height_3d_ft.reset();
  nothing.height_3d_ft.reset();
  nothing.flight_level.reset();
  nothing.aircraft_address.reset();
  untracked.track_number.reset();
  std::vector<ax::cat048::Record> recs{r, mode_c, nothing, untracked};
  std::vector<std::uint8_t> bytes;
  ASSERT_FALSE(ax::encode_block(std::span<const ax::cat048::Record>(recs), bytes));
  // a time of day of 86400 s (raw 0xA8C000: beyond the day) is out of limits: dropped, counted
  // (I010, I140, I040)
  const std::vector<std::uint8_t> beyond_the_day = {48, 0, 13, 0xD0, 20, 4, 0xA8, 0xC0, 0x00, 0x19, 0x00, 0x40, 0x00};
  br.process(bytes, std::nullopt);
  br.process(beyond_the_day, std::nullopt);
  ASSERT_EQ(plots.size(), 4u);
  EXPECT_EQ(plots[0].elevation_source, ElevationSource::kMeasured);
  EXPECT_TRUE(plots[0].has_address);
  EXPECT_EQ(plots[0].address, 0x3430D8u);
  const RadarFrame frame(site);
  EXPECT_NEAR(frame.polar_to_geodetic(plots[0].polar).height_m, 34000.0 * 0.3048, 1e-3);
  EXPECT_EQ(plots[1].elevation_source, ElevationSource::kFromModeC);
  EXPECT_NEAR(frame.polar_to_geodetic(plots[1].polar).height_m, 35000.0 * 0.3048, 1e-3);
  EXPECT_EQ(plots[2].elevation_source, ElevationSource::kNone);
  EXPECT_EQ(plots[2].polar.elevation_deg, 0.0);
  EXPECT_FALSE(plots[2].has_address);
  EXPECT_TRUE(plots[0].has_track_number);
  EXPECT_FALSE(plots[3].has_track_number);  // published as an untracked plot, not dropped
  EXPECT_EQ(br.counter("cat048.no_track_number"), 1u);
  EXPECT_EQ(br.counter("cat048.records"), 5u);
  EXPECT_EQ(br.counter("cat048.published"), 4u);
  EXPECT_EQ(br.counter("cat048.dropped.out_of_limits"), 1u);
  EXPECT_EQ(br.counter("cat048.elevation.i110"), 2u);  // r and untracked
  EXPECT_EQ(br.counter("cat048.elevation.mode_c"), 1u);
  EXPECT_EQ(br.counter("cat048.elevation.none"), 1u);
}

TEST(Bridge, Cat001TracksKeepTheirTrackNumberAndTimesResolveAgainstTheReceiveTime) {
  // CroatiaControl's seven CAT001 tracks (SAC 25 / SIC 201, I141 256.1-256.5 s) and a CAT002
  // sector crossing (time of day 45826.18 s, 2 s after them). The site is invented; the receive
  // time is 2 s after the sector message.
  const auto file = read_file(kData + "croatiacontrol_cat001_002.ast");
  const ax::BlockRecording rec = ax::parse_ast(file);
  ASSERT_FALSE(rec.error);
  Harness h(config(25, 201, Geodetic{45.8, 16.0, 120.0}), std::nullopt);
  auto& br = h.br;
  const auto& plots = h.plots;
  const double midnight = 1462406400.0;  // any date
  const Time received = midnight + 45826.18 + 2.0;
  for (const auto& b : rec.blocks) br.process(b.bytes, bridge::TimeReference{received, std::nullopt});
  ASSERT_EQ(plots.size(), 7u);
  const std::vector<TrackNumber> tracks = {3762, 3957, 3530, 3432, 3297, 3088, 3853};
  for (std::size_t i = 0; i < plots.size(); ++i) {
    EXPECT_TRUE(plots[i].has_track_number);
    EXPECT_EQ(plots[i].track_number, tracks[i]);
    EXPECT_EQ(plots[i].elevation_source, ElevationSource::kFromModeC);
    EXPECT_GT(plots[i].time, received - 4.5);  // I141 256.10-256.46 s: 45824.10-45824.46 s of the day
    EXPECT_LT(plots[i].time, received - 3.5);
  }
  // I141 256.1015625 s modulo 512: 45826.1015625 s of the day (89 x 512 + 256.10)
  EXPECT_DOUBLE_EQ(plots[0].time, midnight + 89 * 512.0 + 256.1015625);
  EXPECT_EQ(br.counter("cat001.records"), 7u);
  EXPECT_EQ(br.counter("cat001.no_track_number"), 0u);
  EXPECT_EQ(br.counter("cat002.records"), 1u);
  EXPECT_EQ(br.counter("cat002.sector_crossing"), 1u);
}

TEST(Bridge, Cat001TimeReferenceFallsBackToTheLatestFullTimeOfDay) {
  // No recording or receive time, but a date: a CAT002 north marker's full time of day is the
  // reference of the truncated times that follow. Before any, the plot cannot be timed.
  const auto day = bridge::parse_date(kDate);
  Harness h(config(20, 130, kInventedSpanishSite), day);
  auto& br = h.br;
  const auto& plots = h.plots;
  ax::cat001::Record plot;
  plot.data_source = ax::DataSourceId{20, 130};
  plot.descriptor = ax::cat001::TargetReportDescriptor{};
  plot.polar = ax::PolarPosition{50.0, 10.0};
  plot.truncated_time_of_day_s = 10.5;  // 66058.5 = 129 x 512 + 10.5
  ax::cat002::Record marker;
  marker.data_source = ax::DataSourceId{20, 130};
  marker.message_type = ax::cat002::kNorthMarker;
  marker.time_of_day_s = 66055.0;
  std::vector<std::uint8_t> first, then;
  ASSERT_FALSE(ax::encode_block(std::span<const ax::cat001::Record>(&plot, 1), first));
  ASSERT_FALSE(ax::encode_block(std::span<const ax::cat002::Record>(&marker, 1), then));
  ASSERT_FALSE(ax::encode_block(std::span<const ax::cat001::Record>(&plot, 1), then));
  br.process(first, bridge::TimeReference{});
  EXPECT_TRUE(plots.empty());
  EXPECT_EQ(br.counter("cat001.dropped.no_time_reference"), 1u);
  br.process(then, bridge::TimeReference{});
  ASSERT_EQ(plots.size(), 1u);
  EXPECT_DOUBLE_EQ(plots[0].time, *day + 129 * 512.0 + 10.5);
  EXPECT_EQ(plots[0].elevation_source, ElevationSource::kNone);
  EXPECT_EQ(br.counter("cat001.records"), 2u);
  EXPECT_EQ(br.counter("cat001.published") + br.counter("cat001.dropped.no_time_reference"), 2u);
  EXPECT_NE(h.log.str().find("no time to resolve it against"), std::string::npos) << h.log.str();
}

TEST(Bridge, Cat002MessagesAreCountedByTypeNotPublished) {
  Harness h(config(20, 130, kInventedSpanishSite), bridge::parse_date(kDate));
  auto& br = h.br;
  std::vector<ax::cat002::Record> msgs;
  for (std::uint8_t type : {1, 1, 2, 2, 2, 3, 8, 9, 200}) {
    ax::cat002::Record m;
    m.data_source = ax::DataSourceId{20, 130};
    m.message_type = type;
    m.time_of_day_s = 1000.0 + 4.0 * static_cast<double>(msgs.size());
    if (type == 1) m.antenna_period_s = 4.0;
    msgs.push_back(m);
  }
  std::vector<std::uint8_t> bytes;
  ASSERT_FALSE(ax::encode_block(std::span<const ax::cat002::Record>(msgs), bytes));
  br.process(bytes, std::nullopt);
  EXPECT_TRUE(h.plots.empty());
  EXPECT_EQ(br.counter("cat002.records"), 9u);
  EXPECT_EQ(br.counter("cat002.north_marker.20/130"), 2u);
  EXPECT_EQ(br.counter("cat002.sector_crossing"), 3u);
  EXPECT_EQ(br.counter("cat002.south_marker"), 1u);
  EXPECT_EQ(br.counter("cat002.blind_zone_filtering_on"), 1u);
  EXPECT_EQ(br.counter("cat002.blind_zone_filtering_off"), 1u);
  EXPECT_EQ(br.counter("cat002.other_message"), 1u);
  const auto stats = nlohmann::json::parse(br.counters_json());
  EXPECT_DOUBLE_EQ(stats.at("scans").at("20/130").at("mean_interval_s").get<double>(), 4.0);
  EXPECT_NE(br.brief().find("cat002 9"), std::string::npos) << br.brief();
}

TEST(Replay, GpsBlocksTakeTheirTrailerTimeAsTimeReference) {
  // A .gps block's trailer time of day is the reference of its CAT001 truncated times: a plot
  // before any full time of day is timed by it (without it, dropped as no_time_reference).
  const auto day = bridge::parse_date(kDate);
  ax::cat001::Record plot;
  plot.data_source = ax::DataSourceId{20, 130};
  plot.descriptor = ax::cat001::TargetReportDescriptor{};
  plot.polar = ax::PolarPosition{50.0, 10.0};
  plot.truncated_time_of_day_s = 10.5;  // 66058.5 = 129 x 512 + 10.5
  std::vector<std::uint8_t> bytes;
  ASSERT_FALSE(ax::encode_block(std::span<const ax::cat001::Record>(&plot, 1), bytes));
  ax::BlockRecording rec;
  rec.blocks.push_back(ax::RecordedBlock{bytes, 2200, 66060.0});
  const auto units = bridge::gps_units(rec);
  ASSERT_EQ(units.size(), 1u);
  EXPECT_EQ(units[0].reference.recording_tod_s, std::optional<double>(66060.0));
  EXPECT_FALSE(units[0].reference.external);
  EXPECT_EQ(units[0].pace_s, std::optional<double>(66060.0));
  Harness h(config(20, 130, kInventedSpanishSite), day);
  h.br.process(units[0].bytes, units[0].reference);
  ASSERT_EQ(h.plots.size(), 1u);
  EXPECT_DOUBLE_EQ(h.plots[0].time, *day + 129 * 512.0 + 10.5);
  EXPECT_EQ(h.br.counter("cat001.dropped.no_time_reference"), 0u);
  // .ast blocks have no recording time: no reference
  const auto ast = bridge::ast_units(rec);
  ASSERT_EQ(ast.size(), 1u);
  EXPECT_FALSE(ast[0].reference.recording_tod_s);
  EXPECT_FALSE(ast[0].reference.external);
}

TEST(Replay, PacingFollowsTheTimeOfDayOverMidnight) {
  using Clock = bridge::ReplayPacer::Clock;
  const auto t0 = Clock::now() + std::chrono::hours(1);  // far ahead: the slot never decides
  bridge::ReplayPacer pacer(2.0, 1e9, t0);
  bridge::ReplayUnit u;
  u.pace_s = 86399.0;
  EXPECT_EQ(pacer.due(u), t0);
  u.pace_s = 1.0;  // two seconds later, on the next day: one second at twice the speed
  EXPECT_EQ(pacer.due(u), t0 + std::chrono::seconds(1));
  u.pace_s = 0.5;  // a small step back stays on that day
  EXPECT_EQ(pacer.due(u), t0 + std::chrono::milliseconds(750));
}
