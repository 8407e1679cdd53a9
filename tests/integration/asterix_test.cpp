// radreg-asterix (the ASTERIX -> DDS bridge) and radreg-sim --asterix: the conversion rules in
// process, a real recording replayed onto DDS, and the whole path sim -> ASTERIX/UDP -> bridge ->
// radregd. DDS domains 160-169, loopback UDP ports 31000-31999.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "asterix/bridge.hpp"
#include "asterix/decoder.hpp"
#include "asterix/encoder.hpp"
#include "asterix/recording.hpp"
#include "io/json_reader.hpp"
#include "io/scenario_file.hpp"
#include "eval/score.hpp"
#include "harness.hpp"
#include "probe.hpp"

using namespace radreg;
using namespace radreg::test;
using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace ax = radreg::asterix;

namespace {

const std::string kSpainGps = std::string(RADREG_TEST_DATA) + "/asterix/spain_sac20_multiradar_6s.gps";
const std::string kSpainCsv = std::string(RADREG_TEST_DATA) + "/asterix/spain_sac20_multiradar_6s.cat048.csv";
constexpr const char* kSpainDate = "2011-03-15";  // the recording has no date: any date will do

// The recording carries no radar sites. These are invented for the tests: plausible inland/coastal
// spots in Spain (near Madrid, Santander, Barcelona, Alicante, Seville), not the real radars.
const char* kSpainRadars[] = {
    R"({ "sac": 20, "sic": 1, "id": 1, "site": { "lat_deg": 40.50, "lon_deg": -3.47, "height_m": 650 } })",
    R"({ "sac": 20, "sic": 4, "id": 4, "site": { "lat_deg": 43.38, "lon_deg": -3.58, "height_m": 700 } })",
    R"({ "sac": 20, "sic": 7, "id": 7, "site": { "lat_deg": 41.33, "lon_deg": 1.92, "height_m": 550 } })",
    R"({ "sac": 20, "sic": 9, "id": 9, "site": { "lat_deg": 38.65, "lon_deg": -0.26, "height_m": 1500 } })",
    R"({ "sac": 20, "sic": 11, "id": 11, "site": { "lat_deg": 37.42, "lon_deg": -5.90, "height_m": 100 } })",
};

std::string bridge_config(const TestRun& run, const std::string& radars, const std::string& extra = "") {
  const fs::path p = run.dir / "bridge.json";
  std::ofstream(p) << "{ \"dds\": { \"domain_id\": " << run.domain << ", \"profiles_file\": \"" << run.profiles
                   << "\" }, \"radars\": [" << radars << "]" << extra << " }";
  return p.string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

nlohmann::json read_stats(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}
std::uint64_t stat(const nlohmann::json& j, const std::string& name) {
  const auto& c = j.at("counters");
  return c.contains(name) ? c.at(name).get<std::uint64_t>() : 0;
}

/// What the recording holds, decoded by the lib: per SIC, CAT048 records, those with an I040
/// position, and test targets (I020 TST) with a position.
struct SpainCounts {
  std::map<int, std::size_t> records, with_position, test_targets;
  std::size_t total = 0;
};
SpainCounts count_spain() {
  std::ifstream in(kSpainGps, std::ios::binary);
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), {});
  const ax::BlockRecording rec = ax::parse_gps(file);
  SpainCounts c;
  for (const auto& b : rec.blocks) {
    const ax::DecodeResult r = ax::decode(b.bytes);
    for (const auto& d : r.records) {
      const auto* p = std::get_if<ax::cat048::Record>(&d.value);
      if (!p) continue;
      const int sic = p->data_source ? p->data_source->sic : -1;
      ++c.total;
      ++c.records[sic];
      if (p->polar) {
        ++c.with_position[sic];
        if (p->descriptor && p->descriptor->tst) ++c.test_targets[sic];
      }
    }
  }
  return c;
}

std::size_t sum(const std::map<int, std::size_t>& m, const std::set<int>& keys = {}) {
  std::size_t n = 0;
  for (const auto& [k, v] : m)
    if (keys.empty() || keys.count(k)) n += v;
  return n;
}

bool wait_for_text(const std::string& path, const std::string& text, std::chrono::milliseconds t) {
  return Probe::eventually([&] { return read_text(path).find(text) != std::string::npos; }, t);
}

/// With the loopback profile, a DDS participant created after another one in the same process
/// does not discover its peers. ctest runs each test in its own process; when several DDS tests
/// of this file run in one process (--gtest_filter='Asterix*'), every one but the first re-runs
/// itself alone in a child process and reports its result. True: the child ran the test.
bool ran_in_child_process() {
  static int dds_tests = 0;
  if (dds_tests++ == 0) return false;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = std::string(info->test_suite_name()) + "." + info->name();
  const std::string log = (fs::path(::testing::TempDir()) / ("radreg-" + name + "-" + std::to_string(getpid()) + ".log")).string();
  Process child({fs::read_symlink("/proc/self/exe").string(), "--gtest_filter=" + name}, log);
  EXPECT_EQ(child.wait_exit(300s), 0) << read_text(log);
  if (!::testing::Test::HasFailure()) fs::remove(log);
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The conversion logic, in process (no DDS)

TEST(AsterixBridge, ElevationFromHeightInvertsTheWgs84Geometry) {
  const RadarFrame frame(Geodetic{40.5, -3.47, 650.0});
  for (double range : {2'000.0, 50'000.0, 200'000.0, 400'000.0})
    for (double az : {0.0, 77.0, 181.0, 359.0})
      for (double el : {-2.0, 0.0, 0.3, 3.0, 25.0}) {
        const Geodetic g = frame.polar_to_geodetic(Polar{range, az, el});
        const auto back = bridge::elevation_from_height(frame, range, az, g.height_m);
        ASSERT_TRUE(back.has_value()) << range << " " << az << " " << el;
        EXPECT_NEAR(*back, el, 1e-7) << range << " " << az << " " << el;
      }
  // at 200 km, Earth curvature is worth ~0.9 deg: a flat-earth asin(dh / R) would be far off
  const Geodetic g = frame.polar_to_geodetic(Polar{200'000.0, 45.0, 1.0});
  const double flat = std::asin((g.height_m - 650.0) / 200'000.0) * 180.0 / M_PI;
  EXPECT_GT(flat - 1.0, 0.5);
  // a height the range cannot reach
  EXPECT_FALSE(bridge::elevation_from_height(frame, 10'000.0, 0.0, 12'000.0).has_value());
  EXPECT_FALSE(bridge::elevation_from_height(frame, 0.0, 0.0, 650.0).has_value());
}

TEST(AsterixBridge, TimeOfDayGetsTheDateAndRollsOverMidnight) {
  const auto day = bridge::parse_date("2020-02-29");
  ASSERT_TRUE(day.has_value());
  EXPECT_EQ(*day, 1582934400.0);
  EXPECT_FALSE(bridge::parse_date("2021-02-29").has_value());
  EXPECT_FALSE(bridge::parse_date("2020-2-29").has_value());

  bridge::TodResolver r(day);
  EXPECT_EQ(r.resolve(86390.0, std::nullopt), *day + 86390.0);
  EXPECT_EQ(r.resolve(86385.0, std::nullopt), *day + 86385.0);   // a small step back: same day
  EXPECT_EQ(r.resolve(5.0, std::nullopt), *day + 86400.0 + 5.0); // back by > 12 h: the next day
  EXPECT_EQ(r.resolve(86399.0, std::nullopt), *day + 86399.0);   // a late one from before midnight
  EXPECT_EQ(r.resolve(10.0, std::nullopt), *day + 86410.0);
  EXPECT_EQ(r.day_changes(), 3u);

  bridge::TodResolver none;
  EXPECT_FALSE(none.resolve(100.0, std::nullopt).has_value());
  // without a date, the nearest instant to the reference (e.g. a capture time just after midnight)
  EXPECT_EQ(none.resolve(86399.0, *day + 86400.0 + 2.0), *day + 86399.0);
}

TEST(AsterixBridge, RecordsBecomeSamplesWithTheDocumentedUnits) {
  TestRun run("asterix-convert", 160);
  const std::string cfg_path = bridge_config(
      run, R"({ "sac": 20, "sic": 4, "id": 44, "site": { "lat_deg": 43.38, "lon_deg": -3.58, "height_m": 700, "geoid_undulation_m": 50 } })",
      ", \"date\": \"2011-03-15\"");
  const bridge::BridgeConfig cfg = bridge::load_bridge_config(cfg_path);
  std::ostringstream log;
  bridge::Bridge br(cfg, bridge::parse_date(*cfg.date), log);
  std::vector<RadarPlot> plots;
  std::vector<AdsbReport> adsb;
  br.set_sinks([&](const RadarPlot& p) { plots.push_back(p); }, [&](const AdsbReport& a) { adsb.push_back(a); });
  const double midnight = *bridge::parse_date("2011-03-15");
  const RadarFrame frame(cfg.radars[0].site);

  ax::cat048::Record r;
  r.data_source = ax::DataSourceId{20, 4};
  r.time_of_day_s = 28801.625;
  r.polar = ax::cat048::PolarPosition{100.0, 90.0};
  r.track_number = 46;
  r.mode_3a = ax::cat048::Mode3A{false, false, false, 01234};
  ax::cat048::FlightLevel fl;
  fl.fl = 350.0;
  r.flight_level = fl;
  r.height_3d_ft = 34000.0;
  ax::cat048::Record with_fl_only = r, with_nothing = r, unknown = r, garbled = r;
  with_fl_only.height_3d_ft.reset();
  with_nothing.height_3d_ft.reset();
  with_nothing.flight_level.reset();
  unknown.data_source = ax::DataSourceId{20, 5};
  garbled.height_3d_ft.reset();
  garbled.flight_level->garbled = true;
  std::vector<ax::cat048::Record> recs{r, with_fl_only, with_nothing, unknown, garbled};
  std::vector<std::uint8_t> bytes;
  ASSERT_FALSE(ax::encode_block(std::span<const ax::cat048::Record>(recs), bytes).has_value());

  ax::cat021::Record a;
  a.data_source = ax::DataSourceId{20, 200};
  a.toa_position_s = 28802.0;
  a.position_hr = ax::cat021::Position{43.0, -3.0};
  a.geometric_height_ft = 36000.0;
  a.flight_level = 350.0;
  a.target_address = 0x3430D8;
  a.target_id = "IBE1234";
  ax::cat021::QualityIndicators q;
  q.nacp = 9;
  q.nucp_nic = 8;
  a.quality = q;
  a.ground_vector = ax::cat021::GroundVector{false, 0.125, 90.0};
  a.geo_vertical_rate = ax::cat021::VerticalRate{false, -1000.0};
  ax::cat021::Record no_height = a;
  no_height.geometric_height_ft.reset();
  std::vector<ax::cat021::Record> adsb_recs{a, no_height};
  ASSERT_FALSE(ax::encode_block(std::span<const ax::cat021::Record>(adsb_recs), bytes).has_value());
  bytes.push_back(48);  // a truncated block header at the end: one decode error
  br.process(bytes, std::nullopt);

  ASSERT_EQ(plots.size(), 4u);  // the unknown SAC/SIC is dropped
  const RadarPlot& p = plots[0];
  EXPECT_EQ(p.sensor, 44u);
  EXPECT_DOUBLE_EQ(p.time, midnight + 28801.625);
  EXPECT_DOUBLE_EQ(p.polar.range_m, 185200.0);
  EXPECT_DOUBLE_EQ(p.polar.azimuth_deg, 90.0);
  EXPECT_TRUE(p.has_track_number);
  EXPECT_EQ(p.track_number, 46u);
  EXPECT_TRUE(p.has_mode_3a);
  EXPECT_EQ(p.mode_3a, 01234);
  EXPECT_TRUE(p.has_mode_c);
  EXPECT_DOUBLE_EQ(p.mode_c_height_m, 350.0 * 30.48);
  // I110 height (MSL) + geoid undulation = the ellipsoidal height at the published elevation
  EXPECT_NEAR(frame.polar_to_geodetic(p.polar).height_m, 34000.0 * 0.3048 + 50.0, 1e-3);
  EXPECT_NEAR(frame.polar_to_geodetic(plots[1].polar).height_m, 35000.0 * 0.3048 + 50.0, 1e-3);  // Mode C
  EXPECT_EQ(plots[2].polar.elevation_deg, 0.0);  // neither: 0, and counted
  EXPECT_FALSE(plots[3].has_mode_c);
  EXPECT_EQ(plots[3].polar.elevation_deg, 0.0);
  EXPECT_EQ(br.counter("cat048.elevation.i110"), 1u);
  EXPECT_EQ(br.counter("cat048.elevation.mode_c"), 1u);
  EXPECT_EQ(br.counter("cat048.elevation.none"), 2u);
  EXPECT_EQ(br.counter("cat048.mode_c.invalid"), 1u);
  EXPECT_EQ(br.counter("cat048.dropped.unknown_source"), 1u);
  EXPECT_EQ(br.counter("cat048.unknown_source.20/5"), 1u);
  EXPECT_EQ(br.counter("decode.error"), 1u);
  EXPECT_NE(log.str().find("SAC/SIC 20/5 is not in the config"), std::string::npos) << log.str();

  ASSERT_EQ(adsb.size(), 1u);
  const AdsbReport& b = adsb[0];
  EXPECT_EQ(b.icao24, 0x3430D8u);
  EXPECT_EQ(b.callsign, "IBE1234");
  EXPECT_DOUBLE_EQ(b.time, midnight + 28802.0);
  EXPECT_NEAR(b.position.lat_deg, 43.0, 0.5 * 180.0 / (1 << 30) + 1e-12);  // half an I021/131 LSB
  EXPECT_NEAR(b.position.lon_deg, -3.0, 0.5 * 180.0 / (1 << 30) + 1e-12);
  EXPECT_DOUBLE_EQ(b.position.height_m, 36000.0 * 0.3048);
  EXPECT_DOUBLE_EQ(b.baro_height_m, 350.0 * 30.48);
  EXPECT_NEAR(b.vel_east_mps, 0.125 * 1852.0, 1e-9);  // track 90 deg: due east
  EXPECT_NEAR(b.vel_north_mps, 0.0, 1e-9);
  EXPECT_NEAR(b.vel_up_mps, -1000.0 * 0.3048 / 60.0, 1e-9);
  EXPECT_EQ(b.nacp, 9);
  EXPECT_EQ(b.nic, 8);
  EXPECT_EQ(br.counter("cat021.dropped.no_geometric_height"), 1u);
  fs::remove_all(run.dir);
}

TEST(AsterixBridge, BadConfigIsRejectedNamingTheKey) {
  TestRun run("asterix-badcfg", 160);
  auto fails_with = [&](const std::string& body, const std::string& key) {
    const fs::path p = run.dir / "bad.json";
    std::ofstream(p) << body;
    try {
      bridge::load_bridge_config(p.string());
      ADD_FAILURE() << "accepted: " << body;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    }
  };
  const std::string site = R"("site": { "lat_deg": 40, "lon_deg": -3, "height_m": 600 })";
  fails_with(R"({ "radars": [ { "sac": 20, "sic": 1, "id": 1, "site": { "lat_deg": 40, "lon_deg": -3, "height_m": 600, "alt": 1 } } ] })",
             "radars[0].site.alt");
  fails_with(R"({ "radars": [ { "sac": 20, "sic": 1, "id": 1, "site": { "lat_deg": 40, "lon_deg": -3 } } ] })",
             "radars[0].site.height_m");
  fails_with(R"({ "radars": [ { "sac": 20, "sic": 1, "id": 1, )" + site + R"( }, { "sac": 20, "sic": 1, "id": 2, )" + site + " } ] }",
             "radars[1].sic");
  fails_with(R"({ "radars": [ { "sac": 256, "sic": 1, "id": 1, )" + site + " } ] }", "radars[0].sac");
  fails_with(R"({ "date": "15/03/2011", "radars": [ { "sac": 20, "sic": 1, "id": 1, )" + site + " } ] }", "date");
  fails_with(R"({ "dds": { "domain": 3 }, "radars": [ { "sac": 20, "sic": 1, "id": 1, )" + site + " } ] }", "dds.domain");
  fails_with(R"({ "radars": [] })", "radars");

  // and the executable refuses to start, naming the key
  const fs::path p = run.dir / "bad-site.json";
  std::ofstream(p) << R"({ "radars": [ { "sac": 20, "sic": 4, "id": 4, "site": { "lat_deg": 43, "lon_deg": -3, "height_m": 700, "elevation_m": 5 } } ] })";
  Process bridge({kBin + "/tools/radreg-asterix", "--config", p.string(), "--replay", kSpainGps}, run.log("bridge"));
  EXPECT_EQ(bridge.wait_exit(10s), 2);
  const std::string text = read_text(run.log("bridge"));
  EXPECT_NE(text.find("radars[0].site.elevation_m"), std::string::npos) << text;
  EXPECT_NE(text.find("unknown key"), std::string::npos) << text;
  EXPECT_NE(text.find("bad-site.json"), std::string::npos) << text;
  if (!HasFailure()) fs::remove_all(run.dir);
}

// ---------------------------------------------------------------------------------------------
// Real processes over DDS

TEST(AsterixReplay, SpainMultiradarPlotsAllArriveOnDds) {
  if (ran_in_child_process()) return;
  // What the file holds, two ways: the project's CSV (one row per CAT048 record) and the lib.
  std::size_t csv_rows = 0, csv_with_rho = 0;
  {
    std::ifstream in(kSpainCsv);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      ++csv_rows;
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
      if (f.size() > 4 && !f[4].empty()) ++csv_with_rho;
    }
  }
  const SpainCounts c = count_spain();
  EXPECT_EQ(csv_rows, 770u);  // the shared README's count
  EXPECT_EQ(c.total, 770u);
  EXPECT_EQ(sum(c.with_position), csv_with_rho);
  // Two records have no I040 (TYP 0 "no detection" track messages from SIC 1: not plots) and
  // three are I020 TST test targets (RTQC-style: rho exactly 200 NM with Mode 3/A 7776 and
  // FL 660, or exactly 56 NM): the bridge drops both kinds, so 765 plots remain.
  EXPECT_EQ(c.total - sum(c.with_position), 2u);
  EXPECT_EQ(sum(c.test_targets), 3u);
  const std::size_t expected = sum(c.with_position) - sum(c.test_targets);
  EXPECT_EQ(expected, 765u);

  TestRun run("asterix-replay", 161);
  std::string radars;
  for (const char* r : kSpainRadars) radars += (radars.empty() ? "" : ", ") + std::string(r);
  const std::string cfg = bridge_config(run, radars);
  Probe probe(run.domain, run.profiles, /*listen_inputs=*/true);
  const fs::path stats = run.dir / "stats.json";
  Process bridge({kBin + "/tools/radreg-asterix", "--config", cfg, "--replay", kSpainGps, "--date", kSpainDate,
                  "--wait-readers", "1", "--stats-json", stats.string()},
                 run.log("bridge"));
  ASSERT_EQ(bridge.wait_exit(60s), 0) << read_text(run.log("bridge"));
  // the bridge waited for the acknowledgements before exiting: everything has arrived
  ASSERT_TRUE(Probe::eventually([&] { return probe.plots().size() >= expected; }, 30s))
      << probe.plots().size() << " plots\n" << read_text(run.log("bridge"));
  const std::vector<RadarPlot> plots = probe.plots();
  EXPECT_EQ(plots.size(), expected);
  EXPECT_TRUE(probe.adsb_reports().empty());

  // per radar: every positioned non-test record of that SIC, under the configured id
  std::map<int, std::size_t> per_sensor;
  for (const auto& p : plots) ++per_sensor[static_cast<int>(p.sensor)];
  for (int sic : {1, 4, 7, 9, 11})
    EXPECT_EQ(per_sensor[sic], c.with_position.at(sic) - (c.test_targets.count(sic) ? c.test_targets.at(sic) : 0))
        << "SIC " << sic;
  // the CSV's first row: 20/11, ToD 28801.625, rho 140.4375 NM, theta 123.1402588, track 46, FL 197.5
  const double midnight = *bridge::parse_date(kSpainDate);
  bool found = false;
  for (const auto& p : plots) {
    if (p.sensor != 11 || p.track_number != 46 || p.time != midnight + 28801.625) continue;
    found = true;
    EXPECT_DOUBLE_EQ(p.polar.range_m, 140.4375 * 1852.0);
    EXPECT_NEAR(p.polar.azimuth_deg, 123.1402588, 1e-6);
    EXPECT_TRUE(p.has_mode_c);
    EXPECT_NEAR(p.mode_c_height_m, 197.5 * 30.48, 1e-9);
    EXPECT_EQ(p.mode_3a, 03265);
    // elevation from Mode C over the (invented) site at 100 m: the height matches FL 197.5
    const RadarFrame f(Geodetic{37.42, -5.90, 100.0});
    EXPECT_NEAR(f.polar_to_geodetic(p.polar).height_m, 197.5 * 30.48, 1e-3);
  }
  EXPECT_TRUE(found);
  for (const auto& p : plots) {
    EXPECT_GE(p.time, midnight + 28801.0);
    EXPECT_LE(p.time, midnight + 28809.0);
  }

  const nlohmann::json st = read_stats(stats);
  EXPECT_EQ(stat(st, "cat048.records"), 770u);
  EXPECT_EQ(stat(st, "cat048.published"), expected);
  EXPECT_EQ(stat(st, "cat048.dropped.no_position"), 2u);
  EXPECT_EQ(stat(st, "cat048.dropped.test_target"), 3u);
  EXPECT_EQ(stat(st, "cat048.dropped.unknown_source"), 0u);
  EXPECT_EQ(stat(st, "cat048.elevation.i110") + stat(st, "cat048.elevation.mode_c") + stat(st, "cat048.elevation.none"),
            expected);
  EXPECT_EQ(stat(st, "decode.error"), 0u);
  EXPECT_EQ(stat(st, "cat034.north_marker.20/4"), 1u);  // about one scan of each radar
  EXPECT_GT(stat(st, "block.unsupported.cat008"), 0u);  // categories radreg does not decode: counted
  // the file's CAT001 plots and tracks (1534) come from radars that are not in the config:
  // counted per source, not published; its CAT002 messages (66) are counted
  EXPECT_EQ(stat(st, "cat001.records"), 1534u);
  EXPECT_EQ(stat(st, "cat001.dropped.unknown_source"), 1534u);
  EXPECT_EQ(stat(st, "cat001.unknown_source.20/130"), 122u);
  EXPECT_EQ(stat(st, "cat002.records"), 66u);
  if (!HasFailure()) fs::remove_all(run.dir);
}

TEST(AsterixReplay, UnknownSacSicIsCountedNotPublished) {
  if (ran_in_child_process()) return;
  const SpainCounts c = count_spain();
  TestRun run("asterix-unknown", 162);
  // only SIC 4 and 7 are configured: SIC 1, 9 and 11 are unknown
  const std::string cfg = bridge_config(run, std::string(kSpainRadars[1]) + ", " + kSpainRadars[2],
                                        ", \"date\": \"" + std::string(kSpainDate) + "\"");
  Probe probe(run.domain, run.profiles, /*listen_inputs=*/true);
  const fs::path stats = run.dir / "stats.json";
  Process bridge({kBin + "/tools/radreg-asterix", "--config", cfg, "--replay", kSpainGps, "--speed", "50",
                  "--wait-readers", "1", "--stats-json", stats.string()},
                 run.log("bridge"));
  ASSERT_EQ(bridge.wait_exit(60s), 0) << read_text(run.log("bridge"));
  const std::size_t expected = c.with_position.at(4) + c.with_position.at(7) -
                               (c.test_targets.count(4) ? c.test_targets.at(4) : 0) -
                               (c.test_targets.count(7) ? c.test_targets.at(7) : 0);
  ASSERT_TRUE(Probe::eventually([&] { return probe.plots().size() >= expected; }, 30s)) << probe.plots().size();
  std::this_thread::sleep_for(200ms);  // nothing more may come
  const auto plots = probe.plots();
  EXPECT_EQ(plots.size(), expected);
  for (const auto& p : plots) EXPECT_TRUE(p.sensor == 4 || p.sensor == 7) << p.sensor;

  const nlohmann::json st = read_stats(stats);
  const std::size_t unknown = c.records.at(1) + c.records.at(9) + c.records.at(11);
  EXPECT_EQ(stat(st, "cat048.dropped.unknown_source"), unknown);
  EXPECT_EQ(stat(st, "cat048.unknown_source.20/1"), c.records.at(1));
  EXPECT_EQ(stat(st, "cat048.unknown_source.20/9"), c.records.at(9));
  EXPECT_EQ(stat(st, "cat048.unknown_source.20/11"), c.records.at(11));
  EXPECT_EQ(stat(st, "cat048.published"), expected);
  // reported on stderr: a rate-limited message per source and the summary at exit
  const std::string log = read_text(run.log("bridge"));
  EXPECT_NE(log.find("SAC/SIC 20/9 is not in the config"), std::string::npos) << log;
  EXPECT_NE(log.find("cat048.unknown_source.20/11"), std::string::npos) << log;
  if (!HasFailure()) fs::remove_all(run.dir);
}

TEST(AsterixReplay, SpainCat001IntoRadregdEveryRecordAccountedFor) {
  if (ran_in_child_process()) return;
  // A legacy primary+SSR radar's CAT001 plots (no track numbers, Mode C, no Mode S) and its
  // CAT002 north markers, 9 minutes (the tests/data slice of the shared 48-minute recording),
  // replayed through the bridge into radregd: radregd tracks the plots itself (track_numbers
  // auto), and every record is accounted for on both sides of DDS.
  TestRun run("asterix-cat001", 165);
  const std::string gps = std::string(RADREG_TEST_DATA) + "/asterix/spain_sac20_cat001_cat002_9min.gps";
  // the site is not in the recording: invented (inland Spain), as in tests/unit/bridge
  const std::string site = R"("site": { "lat_deg": 40.0, "lon_deg": -4.0, "height_m": 700 })";
  const std::string bridge_cfg = bridge_config(run, R"({ "sac": 20, "sic": 130, "id": 130, )" + site + " }");
  // the scan period: 4.0 s, the mean interval of the file's north markers (tests/unit/bridge)
  const std::string daemon_cfg = run.config(radar_json(130, 40.0, -4.0, 700.0, 4.0));
  Process daemon({kBin + "/daemon/radregd", "--config", daemon_cfg}, run.log("radregd"));
  ASSERT_TRUE(daemon.started());
  Probe probe(run.domain, run.profiles);
  ASSERT_TRUE(probe.wait_daemon(30s)) << "radregd not seen on DDS";
  const fs::path stats = run.dir / "stats.json";
  Process bridge({kBin + "/tools/radreg-asterix", "--config", bridge_cfg, "--replay", gps, "--date", kSpainDate,
                  "--wait-readers", "1", "--stats-json", stats.string()},
                 run.log("bridge"));
  ASSERT_EQ(bridge.wait_exit(120s), 0) << read_text(run.log("bridge"));
  const nlohmann::json st = read_stats(stats);
  const std::uint64_t records = stat(st, "cat001.records");
  EXPECT_EQ(records, 5255u);
  std::uint64_t dropped = 0;
  for (const auto& [k, v] : st.at("counters").items())
    if (k.rfind("cat001.dropped.", 0) == 0) dropped += v.get<std::uint64_t>();
  const std::uint64_t published = stat(st, "cat001.published");
  EXPECT_EQ(published + dropped, records);
  EXPECT_EQ(published, 5255u);  // every record of this radar is a plot (tests/unit/bridge)
  EXPECT_EQ(stat(st, "cat002.north_marker.20/130"), 136u);
  // radregd received every plot the bridge published (the bridge waited for acknowledgements),
  // and each is accepted (published or held by its tentative track) or rejected under a reason
  ASSERT_TRUE(Probe::eventually([&] { return probe.has_status() && probe.counter(Counter::kPlotReceived) == published; }, 30s))
      << probe.counter(Counter::kPlotReceived) << " of " << published << " plots\n" << read_text(run.log("radregd"));
  ASSERT_TRUE(Probe::eventually(
      [&] {
        return probe.counter(Counter::kPlotAccepted) == probe.counter(Counter::kPlotHeld) + probe.counter(Counter::kTrackPublished);
      },
      30s));
  // (FilteredTrack is best-effort: the probe may miss a few under load, never see more)
  ASSERT_TRUE(Probe::eventually([&] { return probe.tracks().size() * 100 >= probe.counter(Counter::kTrackPublished) * 95; }, 30s))
      << probe.tracks().size() << " of " << probe.counter(Counter::kTrackPublished) << " published states seen";
  EXPECT_LE(probe.tracks().size(), probe.counter(Counter::kTrackPublished));
  const msg::DaemonStatus status = probe.status();
  std::uint64_t rejected = 0;
  for (const auto& c : status.counters())
    if (c.name().to_string().rfind("plot.rejected.", 0) == 0) rejected += c.value();
  EXPECT_EQ(probe.counter(Counter::kPlotAccepted) + rejected, published);
  EXPECT_LT(rejected, published / 100) << "more than 1 % of a real radar's plots rejected";
  // radreg's own tracks: confirmed, in radreg's number range, flagged as radreg's numbers
  EXPECT_GT(probe.counter(Counter::kTrackConfirmed), 20u);
  const std::vector<FilteredTrack> tracks = probe.tracks();
  ASSERT_FALSE(tracks.empty());
  std::set<TrackNumber> numbers;
  for (const auto& t : tracks) {
    EXPECT_EQ(t.sensor, 130u);
    EXPECT_EQ(t.number_owner, NumberOwner::kRadreg);
    numbers.insert(t.track_number);
  }
  // most plots belong to tracks: aircraft, not clutter (this radar's plots are SSR replies)
  EXPECT_GT(tracks.size(), published / 2);
  std::cout << "[ cat001   ] " << published << " plots, " << tracks.size() << " published states on " << numbers.size()
            << " own tracks, " << probe.counter(Counter::kPlotHeld) << " held, " << rejected << " rejected\n";
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait_exit(20s), 0);
  if (!HasFailure()) fs::remove_all(run.dir);
}

TEST(AsterixEndToEnd, SimOverUdpThroughTheBridgeIntoRadregd) {
  if (ran_in_child_process()) return;
  TestRun run("asterix-e2e", 163);
  const std::string port = "31163";
  const std::string scenario = std::string(RADREG_TEST_DATA) + "/scenarios/e2e-short.json";
  const Scenario sc = load_scenario(scenario);
  const SimOutput sim = simulate_file(sc);
  ASSERT_FALSE(sim.radars.at(0).plots.empty());
  const auto& site = sc.radars.at(0).site;
  const std::string daemon_cfg = run.config(radar_json(1, site.lat_deg, site.lon_deg, site.height_m, sc.radars.at(0).scan_period_s));
  // the bridge maps the simulator's SAC/SIC 0/1 to radar 1 at the scenario's site; the date is
  // the scenario's UTC date (the first time of day is taken on it)
  const std::time_t t0 = static_cast<std::time_t>(sim.radars.at(0).plots.front().plot.time);
  char date[16];
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&t0));
  std::ostringstream radar;
  radar.precision(12);
  radar << R"({ "sac": 0, "sic": 1, "id": 1, "site": { "lat_deg": )" << site.lat_deg << ", \"lon_deg\": " << site.lon_deg
        << ", \"height_m\": " << site.height_m << " } }";
  const std::string bridge_cfg = bridge_config(run, radar.str(), ", \"date\": \"" + std::string(date) + "\"");

  Process daemon({kBin + "/daemon/radregd", "--config", daemon_cfg}, run.log("radregd"));
  ASSERT_TRUE(daemon.started());
  Probe probe(run.domain, run.profiles);
  ASSERT_TRUE(probe.wait_daemon(30s)) << "radregd not seen on DDS";
  const fs::path stats = run.dir / "stats.json";
  Process bridge({kBin + "/tools/radreg-asterix", "--config", bridge_cfg, "--listen", "127.0.0.1:" + port,
                  "--wait-readers", "1", "--idle-exit", "3", "--stats-period", "2", "--stats-json", stats.string()},
                 run.log("bridge"));
  ASSERT_TRUE(wait_for_text(run.log("bridge"), "ready: listening", 20s)) << read_text(run.log("bridge"));
  Process player({kBin + "/tools/radreg-sim", "--scenario", scenario, "--speed", "100", "--asterix", "127.0.0.1:" + port},
                 run.log("sim"));
  ASSERT_EQ(player.wait_exit(120s), 0) << read_text(run.log("sim"));
  ASSERT_EQ(bridge.wait_exit(30s), 0) << read_text(run.log("bridge"));

  const nlohmann::json st = read_stats(stats);
  // every sample made the trip: nothing lost on loopback UDP, nothing dropped by the bridge
  EXPECT_EQ(stat(st, "cat048.published"), sim.radars.at(0).plots.size());
  EXPECT_EQ(stat(st, "cat021.published"), sim.adsb.size());
  EXPECT_EQ(stat(st, "cat048.elevation.i110"), sim.radars.at(0).plots.size());
  EXPECT_EQ(stat(st, "decode.error"), 0u);

  ASSERT_TRUE(Probe::eventually([&] { return probe.tracks().size() >= sim.radars.at(0).plots.size(); }, 30s))
      << probe.tracks().size() << " of " << sim.radars.at(0).plots.size() << " filtered states";
  ASSERT_TRUE(Probe::eventually([&] { return !probe.biases().empty(); }, 30s)) << "no BiasEstimate published";
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait_exit(20s), 0);

  const std::vector<FilteredTrack> tracks = probe.tracks();
  EXPECT_EQ(tracks.size(), sim.radars.at(0).plots.size());
  std::set<TrackNumber> seen;
  for (const auto& t : tracks) {
    EXPECT_EQ(t.sensor, 1u);
    seen.insert(t.track_number);
  }
  std::set<TrackNumber> numbers;  // every flight's track number (the one on its plots)
  for (const auto& p : sim.radars.at(0).plots) numbers.insert(p.plot.track_number);
  for (const TrackNumber tn : numbers) EXPECT_TRUE(seen.count(tn)) << "no filtered track for " << tn;
  // the measurements survived the ASTERIX quantisation (range 1/256 NM, azimuth 360/2^16 deg,
  // I110 height 25 ft, time 1/128 s): the corrected tracks beat the raw plots as over DDS
  // every recorded state is within 3 km of a truth (its own flight: the tracks are good)
  const std::vector<ScoredState> states = attribute_by_distance(sim, 0, tracks, 3000.0);
  const MaeScore s = score_states(sim, 0, states, 3 * sc.radars.at(0).scan_period_s);
  const MaeScore raw = score_raw(sim, 0);
  EXPECT_EQ(s.false_states, 0u);
  EXPECT_LT(s.all.range_m, raw.all.range_m);
  EXPECT_LT(s.biased.elevation_deg, 0.5 * raw.all.elevation_deg);
  EXPECT_LT(s.biased.azimuth_deg, 0.5 * raw.all.azimuth_deg);
  if (!HasFailure()) fs::remove_all(run.dir);
}

// ---------------------------------------------------------------------------------------------
// radreg-sim's ASTERIX output of the field conditions (no DDS): several radars, each on its own
// SIC; Mode S address in I220, Mode C in I090, no I110 height for a 2-D radar's plots.

TEST(AsterixSim, PlotsCarryAddressModeCAndNoHeightWhenTwoD) {
  TestRun run("asterix-sim-fields", 164);
  // multi-radar cut to 2 minutes and 8 flights; its third radar made 2-D with Mode C
  std::ifstream in(std::string(RADREG_TEST_DATA) + "/scenarios/multi-radar.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["traffic"]["source"] = std::string(RADREG_TEST_DATA) + "/scenarios/" + j["traffic"]["source"].get<std::string>();
  j["traffic"]["duration_s"] = 120;
  j["traffic"]["max_tracks"] = 8;
  j["radars"][2]["elevation"] = "none";
  j["radars"][2]["mode_c"] = true;
  const std::string scenario = (run.dir / "scenario.json").string();
  std::ofstream(scenario) << j.dump(1);
  const Scenario sc = load_scenario(scenario);
  const SimOutput sim = simulate_file(sc);
  ASSERT_EQ(sim.radars.size(), 3u);
  for (const auto& r : sim.radars) ASSERT_FALSE(r.plots.empty());

  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ASSERT_GE(fd, 0);
  const int buf = 4 << 20;
  setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &buf, sizeof buf);
  timeval tv{0, 200000};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(31164);
  sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa), 0) << std::strerror(errno);
  Process player({kBin + "/tools/radreg-sim", "--scenario", scenario, "--asap", "--max-rate", "5000", "--sic", "1",
                  "--asterix", "127.0.0.1:31164"},
                 run.log("sim"));
  ASSERT_TRUE(player.started());
  ax::DecodeResult decoded;
  std::vector<std::uint8_t> dgram(65536);
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  int idle = 0;
  while (std::chrono::steady_clock::now() < deadline && idle < 5) {
    const ssize_t n = recv(fd, dgram.data(), dgram.size(), 0);
    if (n > 0) {
      ax::decode(std::span<const std::uint8_t>(dgram.data(), static_cast<std::size_t>(n)), decoded);
      idle = 0;
    } else if (!player.running()) {
      ++idle;  // the player is done: a second without datagrams ends the capture
    }
  }
  close(fd);
  ASSERT_EQ(player.wait_exit(10s), 0) << read_text(run.log("sim"));
  EXPECT_TRUE(decoded.ok());

  std::map<int, std::vector<ax::cat048::Record>> by_sic;
  std::size_t cat021 = 0;
  for (const auto& d : decoded.records) {
    if (const auto* r = std::get_if<ax::cat048::Record>(&d.value)) by_sic[r->data_source->sic].push_back(*r);
    if (std::holds_alternative<ax::cat021::Record>(d.value)) ++cat021;
  }
  EXPECT_EQ(cat021, sim.adsb.size());
  for (std::size_t k = 0; k < 3; ++k) {
    SCOPED_TRACE("radar " + std::to_string(k));
    const auto& plots = sim.radars[k].plots;
    const auto& recs = by_sic[1 + static_cast<int>(k)];
    ASSERT_EQ(recs.size(), plots.size());
    std::size_t with_address = 0, with_mode_c = 0;
    for (std::size_t i = 0; i < plots.size(); ++i) {
      const RadarPlot& p = plots[i].plot;
      const ax::cat048::Record& r = recs[i];
      ASSERT_TRUE(r.polar);
      EXPECT_NEAR(r.polar->rho_m(), p.polar.range_m, 1852.0 / 256);
      EXPECT_EQ(r.aircraft_address.has_value(), p.has_address);
      if (p.has_address) {
        EXPECT_EQ(*r.aircraft_address, p.address);
        ++with_address;
      }
      EXPECT_EQ(r.flight_level.has_value(), p.has_mode_c);
      if (p.has_mode_c) {
        EXPECT_NEAR(r.flight_level->pressure_altitude_m(), p.mode_c_height_m, 0.125 * 30.48 + 1e-9);
        ++with_mode_c;
      }
      EXPECT_EQ(r.height_3d_ft.has_value(), p.elevation_source == ElevationSource::kMeasured);
      ASSERT_TRUE(r.descriptor);
      EXPECT_EQ(r.descriptor->typ, p.has_address ? 5 : p.has_mode_c ? 2 : 1);
    }
    if (k == 1) {
      EXPECT_GT(with_address, 0u);  // Mode S radar
      EXPECT_EQ(with_mode_c, plots.size());
    }
    if (k == 2) {
      EXPECT_EQ(with_mode_c, plots.size());
    }
    if (k == 0) {
      EXPECT_EQ(with_address + with_mode_c, 0u);
    }
  }
  if (!HasFailure()) fs::remove_all(run.dir);
}
