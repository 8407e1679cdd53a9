// The field-condition keys as parsed (strictly, errors naming the key), TrueBias's exact rule,
// determinism of the new scenarios, and the bundled traffic slices against the shared files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "sim_test_util.hpp"

using namespace radreg;
using namespace radreg::test;

// --- parsing ----------------------------------------------------------------------------------

TEST(FieldScenario, ParsesEveryKey) {
  const Scenario clutter = load_scenario(scenario_path("primary-clutter"));
  ASSERT_EQ(clutter.radars.size(), 1u);
  const ScenarioRadar& c = clutter.radars[0];
  EXPECT_EQ(c.track_numbers, TrackNumbering::kNone);
  EXPECT_DOUBLE_EQ(c.false_alarms_per_scan, 30.0);
  EXPECT_DOUBLE_EQ(c.false_alarm_max_elevation_deg, 8.0);
  ASSERT_TRUE(c.nominal_accuracy);
  EXPECT_DOUBLE_EQ(c.nominal_accuracy->range_sigma_m, 100.0);
  EXPECT_DOUBLE_EQ(c.nominal_accuracy->azimuth_sigma_deg, 0.24);
  EXPECT_DOUBLE_EQ(c.nominal_accuracy->elevation_sigma_deg, 0.3);
  EXPECT_DOUBLE_EQ(clutter.traffic.truth_tolerance_m, 80.0);

  const Scenario m = load_scenario(scenario_path("modes-faulty-adsb"));
  const ScenarioRadar& r = m.radars[0];
  EXPECT_EQ(r.track_numbers, TrackNumbering::kUnstable);
  EXPECT_DOUBLE_EQ(r.track_number_lifetime_s, 600.0);
  EXPECT_TRUE(r.mode_s);
  EXPECT_TRUE(r.mode_c);
  EXPECT_DOUBLE_EQ(r.pressure_altitude_offset_m, 150.0);
  EXPECT_EQ(m.adsb_error.nacp, 9);
  ASSERT_EQ(m.adsb_faults.size(), 5u);
  EXPECT_EQ(m.adsb_faults[0].kind, AdsbFaultKind::kPositionOffset);
  EXPECT_EQ(m.adsb_faults[0].flights, 2);
  EXPECT_DOUBLE_EQ(m.adsb_faults[0].offset_m[1], -250.0);
  EXPECT_DOUBLE_EQ(m.adsb_faults[1].offset_s, 1.5);
  EXPECT_DOUBLE_EQ(m.adsb_faults[2].baro_offset_m, 150.0);
  EXPECT_EQ(m.adsb_faults[3].nacp, 5);
  EXPECT_DOUBLE_EQ(m.adsb_faults[3].horizontal_sigma_m, 150.0);
  EXPECT_EQ(m.adsb_faults[4].kind, AdsbFaultKind::kGhost);
  EXPECT_DOUBLE_EQ(m.adsb_faults[4].shift_m[0], 3000.0);

  const Scenario d = load_scenario(scenario_path("drift-step"));
  const PolarError& pe = *d.radars[0].polar;
  EXPECT_DOUBLE_EQ(pe.drift_per_hour.azimuth_offset_deg, 0.06);
  EXPECT_EQ(pe.drift_per_hour.range_offset_m, 0.0);
  ASSERT_EQ(pe.steps.size(), 1u);
  EXPECT_DOUBLE_EQ(pe.steps[0].at_s, 3000.0);
  EXPECT_EQ(pe.steps[0].azimuth_offset_deg, -0.1);
  EXPECT_EQ(pe.steps[0].range_offset_m, -20.0);
  EXPECT_FALSE(pe.steps[0].elevation_offset_deg);

  const Scenario e = load_scenario(scenario_path("enroute-2d"));
  EXPECT_EQ(e.radars[0].elevation, ElevationMeasurement::kNone);
  EXPECT_EQ(e.radars[0].refraction, Refraction::kNone);

  const Scenario mr = load_scenario(scenario_path("multi-radar"));
  ASSERT_EQ(mr.radars.size(), 3u);
  EXPECT_EQ(mr.radars[1].id, 22u);
  EXPECT_TRUE(mr.radars[1].mode_s);
  EXPECT_TRUE(mr.radars[0].polar && !mr.radars[0].cartesian);
  EXPECT_TRUE(mr.radars[2].cartesian && !mr.radars[2].polar);
  EXPECT_DOUBLE_EQ(mr.radars[2].cartesian->noise_sigma_m[2], 90.0);

  // the defaults of an older scenario are the old behaviour
  const Scenario old = load_scenario(scenario_path("paper-s1"));
  const ScenarioRadar& o = old.radars[0];
  EXPECT_EQ(o.track_numbers, TrackNumbering::kRadar);
  EXPECT_EQ(o.false_alarms_per_scan, 0.0);
  EXPECT_FALSE(o.mode_s || o.mode_c);
  EXPECT_EQ(o.elevation, ElevationMeasurement::kMeasured);
  EXPECT_EQ(o.refraction, Refraction::kNone);
  EXPECT_FALSE(o.nominal_accuracy);
  EXPECT_EQ(old.traffic.truth_tolerance_m, 0.0);
  EXPECT_EQ(old.adsb_error.nacp, 9);
  EXPECT_TRUE(old.adsb_faults.empty());
}

namespace {

/// Loads `j` and expects a ConfigError whose message names `key` (and says `what`, if given).
void expect_rejected(const nlohmann::json& j, const std::string& key, const std::string& what = "") {
  const std::string e = rejection(j);
  ASSERT_FALSE(e.empty()) << "accepted, expected an error naming " << key;
  EXPECT_NE(e.find("'" + key + "'"), std::string::npos) << e;
  if (!what.empty()) {
    EXPECT_NE(e.find(what), std::string::npos) << e;
  }
}

}  // namespace

TEST(FieldScenario, RejectsWhatItCannotPlayNamingTheKey) {
  const nlohmann::json clutter = scenario_json("primary-clutter");
  const nlohmann::json faulty = scenario_json("modes-faulty-adsb");
  const nlohmann::json drift = scenario_json("drift-step");
  const nlohmann::json multi = scenario_json("multi-radar");
  ASSERT_EQ(rejection(clutter), "");
  ASSERT_EQ(rejection(faulty), "");
  ASSERT_EQ(rejection(drift), "");
  ASSERT_EQ(rejection(multi), "");

  nlohmann::json j = clutter;
  j["radar"]["track_number"] = "none";  // a typo
  expect_rejected(j, "radar.track_number", "unknown key");
  j = clutter;
  j["radar"]["track_numbers"] = "unstable";  // without its lifetime
  expect_rejected(j, "radar.track_number_lifetime_s", "required");
  j = clutter;
  j["radar"]["track_number_lifetime_s"] = 60;  // a lifetime of stable numbers means nothing
  expect_rejected(j, "radar.track_number_lifetime_s");
  j = clutter;
  j["radar"]["track_numbers"] = "sometimes";
  expect_rejected(j, "radar.track_numbers", "sometimes");
  j = clutter;
  j["radar"]["false_alarms_per_scan"] = -1;
  expect_rejected(j, "radar.false_alarms_per_scan", "out of range");
  j = clutter;
  j["radar"].erase("false_alarms_per_scan");  // a max elevation for no false alarms
  expect_rejected(j, "radar.false_alarm_max_elevation_deg");
  j = clutter;
  j["radar"]["false_alarm_max_elevation_deg"] = 95;
  expect_rejected(j, "radar.false_alarm_max_elevation_deg", "out of range");
  j = clutter;
  j["radar"]["pressure_altitude_offset_m"] = 100;  // without mode_c
  expect_rejected(j, "radar.pressure_altitude_offset_m");
  j = clutter;
  j["radar"]["mode_s"] = "yes";
  expect_rejected(j, "radar.mode_s", "true or false");
  j = clutter;
  j["radar"]["elevation"] = "2d";
  expect_rejected(j, "radar.elevation");
  j = clutter;
  j["radar"]["refraction"] = "4/3 earth";
  expect_rejected(j, "radar.refraction");
  j = clutter;
  j["radar"]["nominal_accuracy"].erase("elevation_sigma_deg");
  expect_rejected(j, "radar.nominal_accuracy.elevation_sigma_deg", "missing");
  j = clutter;
  j["radar"]["nominal_accuracy"]["height_sigma_m"] = 1;
  expect_rejected(j, "radar.nominal_accuracy.height_sigma_m", "unknown key");
  j = clutter;
  j["traffic"]["truth_tolerance_m"] = -5;
  expect_rejected(j, "traffic.truth_tolerance_m", "out of range");

  j = faulty;
  j["adsb_error"]["nacp"] = 12;
  expect_rejected(j, "adsb_error.nacp", "out of range");
  j = faulty;
  j["adsb_faults"][1]["type"] = "clock_drift";
  expect_rejected(j, "adsb_faults[1].type", "clock_drift");
  j = faulty;
  j["adsb_faults"][1]["offset_m"] = 1.0;  // a key of another fault type
  expect_rejected(j, "adsb_faults[1].offset_m", "unknown key");
  j = faulty;
  j["adsb_faults"][0].erase("offset_m");
  expect_rejected(j, "adsb_faults[0].offset_m", "missing");
  j = faulty;
  j["adsb_faults"][3]["flights"] = 0;
  expect_rejected(j, "adsb_faults[3].flights", "out of range");
  j = faulty;
  j["adsb_faults"][4]["shift_m"] = {1.0, 2.0};
  expect_rejected(j, "adsb_faults[4].shift_m");

  j = drift;
  j["radar_error"]["polar"]["steps"][0]["at_s"] = 8000;  // after the end: it would never act
  expect_rejected(j, "radar_error.polar.steps[0].at_s", "out of range");
  j = drift;
  j["radar_error"]["polar"]["steps"].push_back({{"at_s", 1000}, {"azimuth_offset_deg", 0.3}});
  expect_rejected(j, "radar_error.polar.steps[1].at_s", "increasing");
  j = drift;
  j["radar_error"]["polar"]["steps"][0] = {{"at_s", 1000}};
  expect_rejected(j, "radar_error.polar.steps[0].at_s", "at least one");
  j = drift;
  j["radar_error"]["polar"]["steps"][0]["range_sigma_m"] = 10;  // not a bias key
  expect_rejected(j, "radar_error.polar.steps[0].range_sigma_m", "unknown key");
  j = drift;
  j["radar_error"]["polar"]["drift_per_hour"]["range_gain"] = 1e-4;  // no drift of the gain
  expect_rejected(j, "radar_error.polar.drift_per_hour.range_gain", "unknown key");

  j = multi;
  j["radars"][1]["id"] = 21;
  expect_rejected(j, "radars[1].id", "duplicate");
  j = multi;
  j["radars"][2]["mode_z"] = true;
  expect_rejected(j, "radars[2].mode_z", "unknown key");
  j = multi;
  j["radars"][0].erase("radar_error");
  expect_rejected(j, "radars[0].radar_error", "missing");
  j = multi;
  j["radar_error"] = j["radars"][0]["radar_error"];
  expect_rejected(j, "radar_error");
  j = multi;
  j["radar"] = clutter["radar"];
  expect_rejected(j, "radars", "not both");
  j = multi;
  j["radars"] = nlohmann::json::array();
  expect_rejected(j, "radars", "at least one");
}

// --- TrueBias -----------------------------------------------------------------------------------

TEST(TrueBias, BaseThenLatestStepThenDriftFromTheStart) {
  constexpr Time t0 = 1533110400.0;
  const PolarBias base{50.0, 1.0, 0.2, 0.1, 0.0};
  PolarDrift drift;
  drift.azimuth_offset_deg = 0.06;
  drift.time_offset_s = 0.36;
  std::vector<PolarStep> steps(2);
  steps[0].at_s = 3000.0;
  steps[0].azimuth_offset_deg = -0.1;
  steps[0].range_offset_m = -20.0;
  steps[1].at_s = 5000.0;
  steps[1].range_gain = 1.001;
  const TrueBias b(base, drift, steps, t0);
  EXPECT_EQ(b.model(), BiasModel::kPolar);
  EXPECT_FALSE(b.constant());
  EXPECT_EQ(b.step_times(), (std::vector<Time>{t0 + 3000.0, t0 + 5000.0}));
  auto az = [&](double s) { return b.at(t0 + s).polar.azimuth_offset_deg; };
  auto rg = [&](double s) { return b.at(t0 + s).polar.range_offset_m; };
  EXPECT_DOUBLE_EQ(az(0.0), 0.2);
  EXPECT_DOUBLE_EQ(rg(0.0), 50.0);
  EXPECT_DOUBLE_EQ(b.at(t0).polar.time_offset_s, 0.0);
  // just before the step: base + drift
  EXPECT_NEAR(az(2999.5), 0.2 + 0.06 * 2999.5 / 3600.0, 1e-12);
  EXPECT_EQ(rg(2999.5), 50.0);
  // at the step and after: the step's value + the drift since the start (not since the step)
  EXPECT_NEAR(az(3000.0), -0.1 + 0.06 * 3000.0 / 3600.0, 1e-12);
  EXPECT_EQ(rg(3000.0), -20.0);
  EXPECT_NEAR(az(4000.0), -0.1 + 0.06 * 4000.0 / 3600.0, 1e-12);
  EXPECT_EQ(b.at(t0 + 4999.0).polar.range_gain, 1.0);
  // the second step names only the gain: the others keep the first step's values
  EXPECT_EQ(b.at(t0 + 5000.0).polar.range_gain, 1.001);
  EXPECT_EQ(rg(6000.0), -20.0);
  EXPECT_NEAR(az(7200.0), -0.1 + 0.12, 1e-12);
  EXPECT_NEAR(b.at(t0 + 7200.0).polar.time_offset_s, 0.72, 1e-12);
  EXPECT_EQ(b.at(t0 + 7200.0).polar.elevation_offset_deg, 0.1);  // never named, no drift

  // a rigid bias (or a polar one without drift and steps) is constant
  Bias rigid;
  rigid.model = BiasModel::kRigid;
  rigid.rigid.translation_m = Vec3(200, 200, 400);
  const TrueBias c(rigid);
  EXPECT_TRUE(c.constant());
  EXPECT_EQ(c.at(t0 + 1e5).rigid.translation_m, rigid.rigid.translation_m);
  EXPECT_TRUE(c.step_times().empty());
  const TrueBias p(base, PolarDrift{}, {}, t0);
  EXPECT_TRUE(p.constant());
  EXPECT_EQ(p.at(t0 + 1e4).polar.azimuth_offset_deg, 0.2);
  EXPECT_THROW(TrueBias(base, drift, {steps[1], steps[0]}, t0), std::invalid_argument);
}

// --- determinism, and the bundled slices ------------------------------------------------------

TEST(FieldScenario, SameSeedSameSamplesBitForBit) {
  for (const char* name : {"modes-faulty-adsb", "multi-radar", "primary-clutter"}) {
    SCOPED_TRACE(name);
    const Scenario sc = load_scenario(scenario_path(name));
    expect_identical(simulate_file(sc), bundled(name).sim);
    Scenario other = sc;
    other.seed += 1;
    const SimOutput o = simulate_file(other);
    ASSERT_FALSE(o.radars[0].plots.empty());
    EXPECT_NE(o.radars[0].plots[0].plot.polar.range_m, bundled(name).sim.radars[0].plots[0].plot.polar.range_m);
  }
}

TEST(FieldScenario, BundledSlicesGiveTheSamplesOfTheSharedFiles) {
  // tests/data/traffic holds exactly the rows of the shared files inside each scenario's slice:
  // the simulator reads nothing else, so the samples must be the same, bit for bit
  const std::string shared = std::string(RADREG_SHARED) + "/data/";
  int compared = 0;
  for (const char* name : {"primary-clutter", "modes-faulty-adsb", "drift-step", "flightcheck-savan", "multi-radar",
                           "enroute-2d"}) {
    SCOPED_TRACE(name);
    const SimRun& bundled_run = bundled(name);
    const std::string file = std::string(name) == "flightcheck-savan" ? "opensky_savan_vor_calibration_2022.csv.gz"
                                                                       : "opensky_switzerland_2018-08-01.csv.gz";
    if (!std::filesystem::exists(shared + file)) continue;  // the tree builds and tests without ../shared
    Scenario full = bundled_run.scenario;
    full.traffic.source = shared + file;
    expect_identical(simulate_file(full), bundled_run.sim);
    ++compared;
  }
  if (compared == 0) GTEST_SKIP() << "no shared data at " << shared;
  EXPECT_EQ(compared, 6);
}
