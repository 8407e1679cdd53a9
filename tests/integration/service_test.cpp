// radregd as a service: bad input over DDS, restart from state, a radar without ADS-B.
#include <gtest/gtest.h>

#include <algorithm>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "io/scenario_file.hpp"
#include "harness.hpp"
#include "probe.hpp"
#include "state.hpp"

using namespace radreg;
using namespace radreg::test;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {
double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
RadarPlot plot(SensorId s, TrackNumber tn, double t, double r, double az, double el) {
  RadarPlot p;
  p.sensor = s;
  p.has_track_number = true;
  p.track_number = tn;
  p.time = t;
  p.polar = {r, az, el};
  return p;
}
}  // namespace

TEST(Service, BadSamplesAreCountedByReasonAndDropped) {
  TestRun run("bad", 152);
  const std::string cfg = run.config(radar_json(1, 47.482, 8.397, 866.0, 4.0), "", "wall");
  Process daemon({kBin + "/daemon/radregd", "--config", cfg}, run.log("radregd"));
  Probe probe(run.domain, run.profiles);
  ASSERT_TRUE(probe.wait_daemon(30s));
  // Handshake: the writer side matches before the daemon's reader has matched it, and a volatile
  // reader drops what came before its match. Send good plots until one comes back filtered, and
  // count everything below relative to the counters after the handshake.
  double now = wall_now();
  std::uint64_t hs = 0;
  ASSERT_TRUE(Probe::eventually([&] {
    probe.publish(plot(1, 500, now + 0.01 * static_cast<double>(hs++), 50000, 10, 1));
    return !probe.tracks().empty();
  }, 30s));
  ASSERT_TRUE(Probe::eventually([&] { return probe.counter(Counter::kPlotReceived) != ~0ULL; }, 30s));
  // handshake plots may still be in flight: wait until the daemon is quiet — the received count
  // unchanged over half a second (2.5 status periods) and every published track arrived
  std::uint64_t last_received = ~0ULL;
  int quiet_polls = 0;
  ASSERT_TRUE(Probe::eventually([&] {
    const std::uint64_t r = probe.counter(Counter::kPlotReceived);
    const bool quiet = r == last_received && probe.counter(Counter::kTrackPublished) == probe.tracks().size();
    quiet_polls = quiet ? quiet_polls + 1 : 0;
    last_received = r;
    return quiet_polls >= 25;  // polled every 20 ms
  }, 30s));
  const auto n0 = [&] {
    std::map<Counter, std::uint64_t> m;
    for (Counter k : {Counter::kPlotReceived, Counter::kPlotAccepted, Counter::kTrackPublished, Counter::kAdsbReceived})
      m[k] = probe.counter(k);
    return m;
  }();
  const std::size_t tracks0 = probe.tracks().size();
  now = wall_now();
  const double nan = std::nan("");
  probe.publish(plot(1, 1, now, nan, 10, 1));             // non_finite
  probe.publish(plot(1, 1, now, -5000, 10, 1));           // range
  probe.publish(plot(1, 1, now, 50000, 360.0, 1));        // azimuth
  probe.publish(plot(1, 1, now, 50000, 400.0, 1));        // azimuth
  probe.publish(plot(1, 1, now + 1e5, 50000, 10, 1));     // time_future
  probe.publish(plot(1, 1, now - 1e5, 50000, 10, 1));     // time_past
  probe.publish(plot(99, 1, now, 50000, 10, 1));          // unknown_sensor
  RadarPlot untracked = plot(1, 1, now, 50000, 10, 1);
  untracked.has_track_number = false;
  probe.publish(untracked);                               // held: a tentative own track (auto)
  AdsbReport a;
  a.icao24 = 0xabcdef;
  a.time = now;
  a.position = {nan, 8.0, 10000.0};
  probe.publish(a);                                       // non_finite
  a.position = {47.0, 8.0, 1e6};
  probe.publish(a);                                       // position
  probe.publish(plot(1, 1, now, 50000, 10, 1));           // good
  ASSERT_TRUE(Probe::eventually([&] {
    return probe.counter(Counter::kPlotReceived) == n0.at(Counter::kPlotReceived) + 9 && probe.counter(Counter::kAdsbReceived) == n0.at(Counter::kAdsbReceived) + 2;
  }, 30s)) << "status never showed the samples";
  EXPECT_EQ(probe.counter(plot_rejected(Reject::kNonFinite)), 1u);
  EXPECT_EQ(probe.counter(plot_rejected(Reject::kRange)), 1u);
  EXPECT_EQ(probe.counter(plot_rejected(Reject::kAzimuth)), 2u);
  EXPECT_EQ(probe.counter(plot_rejected(Reject::kTimeFuture)), 1u);
  EXPECT_EQ(probe.counter(plot_rejected(Reject::kTimePast)), 1u);
  EXPECT_EQ(probe.counter(plot_rejected(Reject::kUnknownSensor)), 1u);
  EXPECT_EQ(probe.counter(plot_rejected(Reject::kNoTrackNumber)), 0u);  // track_numbers "auto": tracked by radreg
  EXPECT_EQ(probe.counter(Counter::kPlotHeld), 1u);                       // ... as a tentative track, not published
  EXPECT_EQ(probe.counter(Counter::kPlotAccepted), n0.at(Counter::kPlotAccepted) + 2);
  EXPECT_EQ(probe.counter(adsb_rejected(Reject::kNonFinite)), 1u);
  EXPECT_EQ(probe.counter(adsb_rejected(Reject::kPosition)), 1u);
  EXPECT_EQ(probe.counter(Counter::kTrackPublished), n0.at(Counter::kTrackPublished) + 1);
  ASSERT_TRUE(Probe::eventually([&] { return probe.tracks().size() == tracks0 + 1; }, 30s));
  EXPECT_TRUE(daemon.running()) << "radregd died on bad input";
  // radreg-mon sees the live daemon and reports the same counters
  Process mon(cat({kBin + "/tools/radreg-mon", "--once", "--json", "--timeout", "10"}, run.dds_args()), run.log("mon"));
  ASSERT_EQ(mon.wait_exit(20s), 0);
  {
    std::ifstream mi(run.log("mon"));
    std::string text((std::istreambuf_iterator<char>(mi)), {});
    text = text.substr(std::min(text.find('{'), text.size()));
    const auto j = nlohmann::json::parse(text);
    ASSERT_EQ(j["instances"].size(), 1u);
    EXPECT_EQ(j["instances"][0]["instance"], "test");
    EXPECT_EQ(j["instances"][0]["counters"][std::string(counter_name(plot_rejected(Reject::kAzimuth)))], 2);
    EXPECT_EQ(j["instances"][0]["sensors"][0]["sensor"], 1);
    EXPECT_EQ(j["instances"][0]["sensors"][0]["tracks"], 2);  // the handshake's track and the good plot's
  }
  // ... and as OpenMetrics text for Prometheus (names: tools/mon/metrics.hpp)
  Process om(cat({kBin + "/tools/radreg-mon", "--once", "--format", "openmetrics", "--timeout", "10"}, run.dds_args()),
             run.log("mon-openmetrics"));
  ASSERT_EQ(om.wait_exit(20s), 0);
  {
    std::ifstream mi(run.log("mon-openmetrics"));
    const std::string text((std::istreambuf_iterator<char>(mi)), {});
    std::string azimuth = "radreg_" + std::string(counter_name(plot_rejected(Reject::kAzimuth)));
    std::replace(azimuth.begin(), azimuth.end(), '.', '_');
    EXPECT_NE(text.find("# TYPE " + azimuth + " counter\n"), std::string::npos) << text;
    EXPECT_NE(text.find(azimuth + "_total{instance=\"test\"} 2\n"), std::string::npos) << text;
    EXPECT_NE(text.find("radreg_sensor_tracks{instance=\"test\",sensor=\"1\"} 2\n"), std::string::npos) << text;
    EXPECT_NE(text.find("# TYPE radreg_uptime_seconds gauge\n"), std::string::npos) << text;
    EXPECT_EQ(text.substr(text.size() - std::min<std::size_t>(text.size(), 6)), "# EOF\n") << text;
  }
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait_exit(20s), 0);
  // the rejections were logged (rate-limited) with journald priority prefixes
  std::ifstream in(run.log("radregd"));
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("<4>rejected plot of sensor 99: unknown_sensor"), std::string::npos) << text;
  if (!HasFailure()) fs::remove_all(run.dir);
}

TEST(Service, RestartAfterSigkillRestoresTheBiasAndResumesQuickly) {
  TestRun run("restart", 153);
  const std::string scenario = std::string(RADREG_TEST_DATA) + "/scenarios/e2e-short.json";
  const Scenario sc = load_scenario(scenario);
  const fs::path state = run.dir / "state";
  fs::create_directories(state);
  const std::string cfg = run.config(radar_json(1, sc.radars.at(0).site.lat_deg, sc.radars.at(0).site.lon_deg, sc.radars.at(0).site.height_m, 4.0),
                                     ", \"state_dir\": \"" + state.string() + "\"");
  std::uint32_t version_before = 0;
  // one DDS participant for the whole test (a second participant created later in the same
  // process does not discover the peers with the unicast-only loopback profile)
  Probe probe(run.domain, run.profiles);
  {
    Process daemon({kBin + "/daemon/radregd", "--config", cfg}, run.log("radregd1"));
    Process player(cat({kBin + "/tools/radreg-sim", "--scenario", scenario, "--speed", "100"}, run.dds_args()), run.log("sim"));
    ASSERT_TRUE(Probe::eventually([&] { return probe.biases().size() >= 3; }, 60s)) << "no bias estimates";
    version_before = probe.biases().back().version;
    ASSERT_TRUE(Probe::eventually([&] { return fs::exists(state_file(state.string())); }, 30s));
    daemon.signal(SIGKILL);
    daemon.wait_exit(5s);
    player.signal(SIGTERM);
    player.wait_exit(10s);
  }
  const LoadedState saved = load_state(state.string(), {RadarConfig{1, "", sc.radars.at(0).site, 4.0, {}}});
  ASSERT_EQ(saved.entries.size(), 1u);
  const std::uint32_t saved_version = saved.entries.at(1).estimate.version;
  EXPECT_GE(saved_version, 1u);
  EXPECT_LE(saved_version, version_before + 1);

  probe.clear();
  const auto t0 = std::chrono::steady_clock::now();
  Process daemon({kBin + "/daemon/radregd", "--config", cfg}, run.log("radregd2"));
  // plots keep coming, one scan of 30 targets every 4 s, as from a live radar
  const SimOutput sim = simulate_file(sc);
  std::size_t i = 0;
  bool resumed = false;
  double resume_s = 0;
  // (bounded generously: the figure printed below is the measurement, not an assertion — on a
  // loaded 2-core machine discovery alone can take seconds)
  while (std::chrono::steady_clock::now() - t0 < 60s && !resumed) {
    probe.publish(sim.radars.at(0).plots[i++ % sim.radars.at(0).plots.size()].plot);
    std::this_thread::sleep_for(5ms);
    resumed = !probe.tracks().empty();
    resume_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  ASSERT_TRUE(resumed) << "no FilteredTrack after the restart";
  std::cout << "publication resumed " << resume_s << " s after the restart\n";
  // it resumed with the restored bias — the one saved, applied from the first track on, without
  // waiting for a new estimate — and re-published it
  EXPECT_EQ(probe.tracks().front().bias_version, saved_version);
  ASSERT_TRUE(Probe::eventually([&] { return !probe.biases().empty(); }, 30s));
  EXPECT_EQ(probe.biases().front().version, saved_version);
  ASSERT_TRUE(Probe::eventually([&] { return probe.has_status(); }, 30s));
  EXPECT_EQ(probe.counter(Counter::kStateRestored), 1u);
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait_exit(20s), 0);
  if (!HasFailure()) fs::remove_all(run.dir);
}

TEST(Service, ARadarWithoutAdsbKeepsItsBiasAndSaysSo) {
  TestRun run("noadsb", 154);
  const std::string scenario = std::string(RADREG_TEST_DATA) + "/scenarios/e2e-short.json";
  const Scenario sc = load_scenario(scenario);
  const fs::path state = run.dir / "state";
  fs::create_directories(state);
  // radar 2 (another site) has a good bias from an earlier run, but sees no ADS-B traffic now
  const Geodetic site2{46.428, 6.1, 1677.0};
  SavedBias b2;
  b2.site = site2;
  b2.noise = {40, 0.1, 0.15};
  b2.estimate.sensor = 2;
  b2.estimate.version = 5;
  b2.estimate.method = "earlier-run";
  b2.estimate.computed = sc.traffic.start_unix_s - 100;
  b2.estimate.bias.model = BiasModel::kPolar;
  b2.estimate.bias.polar = {45.0, 1.0, 0.16, 0.21, 0.0};
  save_state(state.string(), {{2, b2}});
  const std::string cfg = run.config(radar_json(1, sc.radars.at(0).site.lat_deg, sc.radars.at(0).site.lon_deg, sc.radars.at(0).site.height_m, 4.0) +
                                         ", " + radar_json(2, site2.lat_deg, site2.lon_deg, site2.height_m, 6.0),
                                     ", \"state_dir\": \"" + state.string() + "\"");
  Process daemon({kBin + "/daemon/radregd", "--config", cfg}, run.log("radregd"));
  Probe probe(run.domain, run.profiles);
  Process player(cat({kBin + "/tools/radreg-sim", "--scenario", scenario, "--speed", "100"}, run.dds_args()), run.log("sim"));
  // radar 2 tracks two targets far from every ADS-B flight of the scenario
  std::thread radar2([&] {
    for (int k = 0; k < 60; ++k) {
      const double t = sc.traffic.start_unix_s + 6.0 * k;
      probe.publish(plot(2, 1, t, 60000 + 50 * k, 200.0, 3.0));
      probe.publish(plot(2, 2, t, 90000 - 60 * k, 250.0, 2.0));
      std::this_thread::sleep_for(60ms);
    }
  });
  EXPECT_EQ(player.wait_exit(60s), 0);
  radar2.join();
  auto sensor = [&](SensorId id) {
    const msg::DaemonStatus st = probe.status();
    for (const auto& s : st.sensors())
      if (s.sensor_id() == id) return s;
    return msg::SensorStatus{};
  };
  ASSERT_TRUE(Probe::eventually([&] { return sensor(1).bias_version() > 0 && sensor(2).tracks() == 2; }, 30s))
      << "radar 1 bias v" << sensor(1).bias_version() << ", radar 2 tracks " << sensor(2).tracks() << ", plots accepted "
      << probe.counter(Counter::kPlotAccepted) << ", rejected past " << probe.counter(plot_rejected(Reject::kTimePast));
  const msg::SensorStatus s1 = sensor(1), s2 = sensor(2);
  EXPECT_TRUE(s1.adsb_traffic());
  EXPECT_GE(s1.associated_tracks(), 10u);  // live associations at the end (tracks that left have timed out)
  EXPECT_FALSE(s2.adsb_traffic()) << "radar 2 has no associated ADS-B and must say so";
  EXPECT_EQ(s2.associated_tracks(), 0u);
  // association starts and ends are reported on the status topic
  EXPECT_GE(probe.counter(Counter::kAssociationStarted), 25u);
  EXPECT_LE(probe.counter(Counter::kAssociationStarted), 40u);
  EXPECT_GT(probe.counter(association_ended(AssociationEndReason::kTrackTimeout)) + probe.counter(association_ended(AssociationEndReason::kTmpBelowThreshold)), 0u);
  EXPECT_EQ(s2.bias_version(), 5u) << "radar 2 must keep its last good bias";
  EXPECT_GT(s2.bias_age_s(), 100.0);
  // its filtered tracks use that bias
  bool used = false;
  for (const auto& t : probe.tracks()) used |= t.sensor == 2 && t.bias_version == 5;
  EXPECT_TRUE(used);
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait_exit(20s), 0);
  if (!HasFailure()) fs::remove_all(run.dir);
}

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}
}  // namespace

TEST(Radregd, CheckConfigNamesWhatTheConfigurationPointsAtWrongly) {
  TestRun run("check-config", 171);
  const std::string radar = radar_json(1, 47.0, 8.0, 500.0, 4.0);
  struct Case {
    std::string name, extra, expect;
    std::string profiles;  // empty: the test's loopback profiles
  };
  const fs::path no_dir = run.dir / "no-such-dir";
  const std::vector<Case> cases = {
      {"ok", "", "", ""},
      {"profiles missing", "", "dds.profiles_file", (run.dir / "missing.xml").string()},
      {"state_dir missing", ", \"state_dir\": \"" + no_dir.string() + "\"", "state_dir", ""},
      {"min_pairs > window", ", \"bias\": { \"min_pairs\": 5000, \"max_window_plots\": 1000 }", "bias.min_pairs", ""},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    std::string cfg = run.config(radar, c.extra);
    if (!c.profiles.empty()) {
      std::string text = slurp(cfg);
      text.replace(text.find(run.profiles), run.profiles.size(), c.profiles);
      std::ofstream(cfg) << text;
    }
    if (c.name == "min_pairs > window") {  // the harness's own "bias" block is replaced
      std::string text = slurp(cfg);
      const std::string own = "\"bias\": { \"recompute_interval_s\": 0.5, \"min_new_pairs\": 200 }, ";
      text.erase(text.find(own), own.size());
      std::ofstream(cfg) << text;
    }
    const std::string log = run.log("check-" + std::to_string(&c - cases.data()));
    Process p({kBin + "/daemon/radregd", "--config", cfg, "--check-config"}, log);
    const int rc = p.wait_exit(30s);
    if (c.expect.empty()) {
      EXPECT_EQ(rc, 0) << slurp(log);
    } else {
      EXPECT_EQ(rc, 1) << slurp(log);
      EXPECT_NE(slurp(log).find("'" + c.expect + "'"), std::string::npos) << slurp(log);
    }
  }
  // a participant profile the file does not have
  {
    std::string cfg = run.config(radar);
    std::string text = slurp(cfg);
    text.replace(text.find("\"profiles_file\""), 0, "\"participant_profile\": \"nobody\", ");
    std::ofstream(cfg) << text;
    Process p({kBin + "/daemon/radregd", "--config", cfg, "--check-config"}, run.log("check-profile"));
    EXPECT_EQ(p.wait_exit(30s), 1);
    EXPECT_NE(slurp(run.log("check-profile")).find("no participant profile 'nobody'"), std::string::npos)
        << slurp(run.log("check-profile"));
  }
  // under a systemd watchdog of 1 s a status period of 0.6 s would miss it (the test config has 0.2 s)
  {
    std::string cfg = run.config(radar);
    std::string text = slurp(cfg);
    text.replace(text.find("\"status_period_s\": 0.2"), std::string("\"status_period_s\": 0.2").size(), "\"status_period_s\": 0.6");
    std::ofstream(cfg) << text;
    setenv("WATCHDOG_USEC", "1000000", 1);  // inherited by the child (no WATCHDOG_PID: any process)
    Process p({kBin + "/daemon/radregd", "--config", cfg, "--check-config"}, run.log("check-watchdog"));
    const int rc = p.wait_exit(30s);
    unsetenv("WATCHDOG_USEC");
    EXPECT_EQ(rc, 1);
    EXPECT_NE(slurp(run.log("check-watchdog")).find("'status_period_s'"), std::string::npos) << slurp(run.log("check-watchdog"));
  }
  if (!HasFailure()) fs::remove_all(run.dir);
}

TEST(Service, EndedTracksAreUnregisteredSoNewNumbersKeepAppearing) {
  // 25 000 distinct radar track numbers, one plot each, 0.1 s of data time apart: each track ends
  // (timeout 60 s) long before the last number comes; the FilteredTrack writer's instance limit
  // (20 000) must never bite, because ended tracks are unregistered
  TestRun run("unregister", 172);
  const std::string cfg = run.config(radar_json(1, 47.482, 8.397, 866.0, 4.0));
  Process daemon({kBin + "/daemon/radregd", "--config", cfg}, run.log("radregd"));
  Probe probe(run.domain, run.profiles);
  ASSERT_TRUE(probe.wait_daemon(30s));
  const double t0 = 1.5e9;
  // handshake: until one plot comes back (a volatile reader drops what came before its match)
  std::uint32_t n = 0;
  ASSERT_TRUE(Probe::eventually([&] {
    probe.publish(plot(1, 1 + n, t0 + 0.1 * n, 50000, 10, 1));
    ++n;
    return !probe.tracks().empty();
  }, 30s));
  const std::uint32_t total = 25000;
  while (n < total) {
    const std::uint32_t batch_end = std::min(total, n + 1000);
    for (; n < batch_end; ++n) probe.publish(plot(1, 1 + n, t0 + 0.1 * n, 50000 + (n % 1000) * 100.0, (n % 3600) * 0.1, 1));
    // the daemon keeps up before the next batch (no keep-last overwrite in the reader)
    ASSERT_TRUE(Probe::eventually([&] { return probe.counter(Counter::kPlotReceived) + 50 >= n; }, 30s)) << n;
  }
  ASSERT_TRUE(Probe::eventually([&] {
    const auto tracks = probe.tracks();
    return !tracks.empty() && tracks.back().track_number == total;
  }, 30s)) << "the last track number never appeared";
  EXPECT_EQ(probe.counter(Counter::kTrackWriteRefused), 0u);
  EXPECT_EQ(probe.counter(Counter::kTrackUnregisterErrors), 0u);
  // about every track but the last minute's (600 numbers) ended
  EXPECT_GT(probe.counter(Counter::kTrackEnded), total - 1000);
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait_exit(20s), 0);
  if (!HasFailure()) fs::remove_all(run.dir);
}
