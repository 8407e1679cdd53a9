// End to end over DDS: radregd, radreg-record and radreg-sim as real processes on their own DDS
// domain, over the loopback-only profile.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "io/recording.hpp"
#include "io/scenario_file.hpp"
#include "eval/score.hpp"
#include "geo/correction.hpp"
#include "harness.hpp"

using namespace radreg;
using namespace radreg::test;
using namespace std::chrono_literals;
namespace fs = std::filesystem;


TEST(EndToEnd, FilteredTracksForEveryRadarTrackAndBetterThanRaw) {
  TestRun run("e2e", 150);
  const std::string scenario = std::string(RADREG_TEST_DATA) + "/scenarios/e2e-short.json";
  const Scenario sc = load_scenario(scenario);
  const SimOutput sim = simulate_file(sc);
  const std::string cfg = run.config(radar_json(1, sc.radars.at(0).site.lat_deg, sc.radars.at(0).site.lon_deg, sc.radars.at(0).site.height_m, 4.0));

  Process daemon({kBin + "/daemon/radregd", "--config", cfg}, (run.dir / "radregd.log").string());
  ASSERT_TRUE(daemon.started());
  const std::string rec = (run.dir / "rec.jsonl").string();
  Process recorder(cat({kBin + "/tools/radreg-record", "--out", rec, "--idle-exit", "3"}, run.dds_args()),
                         (run.dir / "record.log").string());
  Process player(cat({kBin + "/tools/radreg-sim", "--scenario", scenario, "--speed", "100", "--wait-readers", "1"},
                           run.dds_args()),
                       (run.dir / "sim.log").string());
  EXPECT_EQ(player.wait_exit(120s), 0) << "radreg-sim failed, see " << run.dir;
  EXPECT_EQ(recorder.wait_exit(60s), 0) << "radreg-record failed, see " << run.dir;
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait_exit(20s), 0) << "radregd did not stop cleanly on SIGTERM";

  const Recording r = read_recording(rec);
  EXPECT_EQ(r.bad_lines, 0u);
  // every radar track of the scenario has filtered states, and one state per plot arrived
  std::set<TrackNumber> seen;
  for (const auto& t : r.tracks) seen.insert(t.track_number);
  std::set<TrackNumber> numbers;  // every flight's track number (the one on its plots)
  for (const auto& p : sim.radars.at(0).plots) numbers.insert(p.plot.track_number);
  for (const TrackNumber tn : numbers) EXPECT_TRUE(seen.count(tn)) << "no filtered track for " << tn;
  EXPECT_EQ(r.tracks.size(), sim.radars.at(0).plots.size());
  ASSERT_FALSE(r.biases.empty()) << "no BiasEstimate published";

  // every recorded state is within 3 km of a truth (its own flight: the tracks are good)
  const std::vector<ScoredState> states = attribute_by_distance(sim, 0, r.tracks, 3000.0);
  const MaeScore s = score_states(sim, 0, states, 3 * sc.radars.at(0).scan_period_s);
  const MaeScore raw = score_raw(sim, 0);
  EXPECT_EQ(s.false_states, 0u);
  EXPECT_LT(s.all.range_m, raw.all.range_m);
  EXPECT_LT(s.all.azimuth_deg, raw.all.azimuth_deg);
  EXPECT_LT(s.all.elevation_deg, raw.all.elevation_deg);
  // after the first bias, the correction is substantial (bias is ~5x the noise here), and the
  // tracks after the swap to a bias are much better than before it
  EXPECT_LT(s.biased.elevation_deg, 0.5 * raw.all.elevation_deg);
  EXPECT_LT(s.biased.azimuth_deg, 0.5 * raw.all.azimuth_deg);
  EXPECT_LT(s.biased.elevation_deg, 0.5 * s.unbiased.elevation_deg);
  // the published bias converged to the truth: its effect within 15 m everywhere in coverage
  const BiasEstimate& last = r.biases.back();
  for (const auto& p : sim.radars.at(0).plots) {
    const Corrected a = correct(last.bias, p.plot.time, p.plot.polar), b = correct(sim.radars.at(0).bias.base(), p.plot.time, p.plot.polar);
    ASSERT_LT((polar_to_enu(a.polar) - polar_to_enu(b.polar)).norm(), 15.0);
  }
  // radreg-eval on the recording agrees with the offline run of the same engine (steady state)
  auto eval_json = [&](const std::vector<std::string>& extra, const std::string& name) {
    const std::string out = run.log(name);
    Process e(cat({kBin + "/tools/radreg-eval", "--scenario", scenario, "--json"}, extra), out);
    EXPECT_EQ(e.wait_exit(120s), 0);
    std::ifstream in(out);
    return nlohmann::json::parse(in);
  };
  const auto live = eval_json({"--tracks", rec}, "eval-live");
  const auto offline = eval_json({"--methods", "radreg"}, "eval-offline");
  for (const char* axis : {"range_m", "elevation_deg", "azimuth_deg"}) {
    const double a = live["methods"]["recording"]["steady"][axis].get<double>();
    const double b = offline["methods"]["radreg"]["steady"][axis].get<double>();
    EXPECT_NEAR(a, b, 0.1 * b) << axis << ": live " << a << " vs offline " << b;
  }
  if (!HasFailure()) fs::remove_all(run.dir);
}

TEST(EndToEnd, BadConfigIsFatalAndNamesTheKey) {
  TestRun run("badcfg", 151);
  const fs::path p = run.dir / "bad.json";
  std::ofstream(p) << "{ \"radars\": [ { \"id\": 1, \"site\": { \"lat_deg\": 95, \"lon_deg\": 8, \"height_m\": 0 },"
                      " \"scan_period_s\": 4 } ] }";
  const std::string log = (run.dir / "out.log").string();
  Process daemon({kBin + "/daemon/radregd", "--config", p.string()}, log);
  EXPECT_EQ(daemon.wait_exit(10s), 1);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("radars[0].site.lat_deg"), std::string::npos) << text;
  EXPECT_NE(text.find("bad.json"), std::string::npos) << text;
  if (!HasFailure()) fs::remove_all(run.dir);
}

TEST(Eval, PaperS2TableHasEveryMethodAndThePaperMethodBeatsRaw) {
  TestRun run("eval", 155);
  const std::string out = run.log("eval");
  Process eval({kBin + "/tools/radreg-eval", "--scenario", std::string(RADREG_TEST_DATA) + "/scenarios/paper-s2.json", "--json"},
               out);
  ASSERT_EQ(eval.wait_exit(240s), 0);
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  for (const char* m : {"raw", "radreg", "paper", "ml", "kalman-h", "alpha-beta", "oracle"})
    ASSERT_TRUE(j["methods"].contains(m)) << m;
  const auto& raw = j["methods"]["raw"]["all"];
  for (const char* m : {"paper", "radreg"}) {
    const auto& a = j["methods"][m]["all"];
    EXPECT_LT(a["range_m"].get<double>(), raw["range_m"].get<double>()) << m;
    EXPECT_LT(a["elevation_deg"].get<double>(), raw["elevation_deg"].get<double>()) << m;
    EXPECT_LT(a["azimuth_deg"].get<double>(), raw["azimuth_deg"].get<double>()) << m;
  }
  // the rigid bias is recovered: its effect at the traffic centroid within a few metres
  EXPECT_LT(j["methods"]["paper"]["bias_effect_error_at_centroid_m"].get<double>(), 10.0);
  // association on paper-s2: every association correct
  EXPECT_GE(j["methods"]["radreg"]["association"]["per_track"]["precision"].get<double>(), 0.995);
  EXPECT_GE(j["methods"]["radreg"]["association"]["per_track"]["recall"].get<double>(), 0.95);
  if (!HasFailure()) fs::remove_all(run.dir);
}
