#include "config.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <set>

#include "io/json_reader.hpp"

using namespace radreg;

namespace {
const char* kGood = R"({
  "instance": "t",
  "dds": { "domain_id": 5, "profiles_file": "p.xml" },
  "radars": [ { "id": 7, "site": { "lat_deg": 47.0, "lon_deg": 8.0, "height_m": 500 }, "scan_period_s": 6,
                "nominal_accuracy": { "range_sigma_m": 40 } } ],
  "input": { "time_reference": "data" },
  "bias": { "window_s": 600 },
  "status_period_s": 0.5
})";

std::string write(const std::string& text) {
  // one file per process and call: ctest runs the tests of this file in parallel processes
  static int n = 0;
  const std::string path = ::testing::TempDir() + "radregd_test_" + std::to_string(::getpid()) + "_" + std::to_string(n++) + ".json";
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& text) {
  try {
    load_config(write(text));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string with(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  return i == std::string::npos ? s : s.replace(i, from.size(), to);
}
}  // namespace

TEST(Config, ParsesValuesAndKeepsDefaults) {
  const DaemonConfig c = load_config(write(kGood));
  EXPECT_EQ(c.restart.instance, "t");
  EXPECT_EQ(c.restart.dds.domain_id, 5);
  // relative paths are resolved against the config file's folder
  EXPECT_EQ(c.restart.dds.profiles_file, ::testing::TempDir() + "p.xml");
  ASSERT_EQ(c.restart.radars.size(), 1u);
  EXPECT_EQ(c.restart.radars[0].id, 7u);
  EXPECT_DOUBLE_EQ(c.restart.radars[0].scan_period_s, 6.0);
  EXPECT_DOUBLE_EQ(c.restart.radars[0].nominal.range_sigma_m, 40.0);
  EXPECT_DOUBLE_EQ(c.restart.radars[0].nominal.azimuth_sigma_deg, RadarConfig{}.nominal.azimuth_sigma_deg);
  EXPECT_EQ(c.live.input.time_reference, TimeReference::kData);
  EXPECT_DOUBLE_EQ(c.restart.bias.window_s, 600.0);
  EXPECT_DOUBLE_EQ(c.live.bias.max_age_s, BiasSchedule{}.max_age_s);
  EXPECT_DOUBLE_EQ(c.live.status_period_s, 0.5);
}

TEST(Config, TheShippedConfigsAreValid) {
  EXPECT_NO_THROW(load_config(std::string(RADREG_TEST_DATA) + "/../../config/radregd.json"));
  EXPECT_NO_THROW(load_config(std::string(RADREG_TEST_DATA) + "/../../config/demo.json"));
}

TEST(Config, RejectsUnknownKeysNamingThem) {
  std::string e = error_of(with(kGood, "\"instance\": \"t\",", "\"instance\": \"t\", \"instnace\": 1,"));
  EXPECT_NE(e.find("'instnace': unknown key"), std::string::npos) << e;
  e = error_of(with(kGood, "\"scan_period_s\": 6,", "\"scan_period_s\": 6, \"scan\": 6,"));
  EXPECT_NE(e.find("'radars[0].scan'"), std::string::npos) << e;
  e = error_of(with(kGood, "\"window_s\": 600", "\"window_s\": 600, \"windw_s\": 1"));
  EXPECT_NE(e.find("'bias.windw_s'"), std::string::npos) << e;
}

TEST(Config, RejectsBadValuesNamingFileAndKey) {
  std::string e = error_of(with(kGood, "\"lat_deg\": 47.0", "\"lat_deg\": 147.0"));
  EXPECT_NE(e.find("radregd_test_"), std::string::npos) << e;
  EXPECT_NE(e.find("'radars[0].site.lat_deg'"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  e = error_of(with(kGood, "\"domain_id\": 5", "\"domain_id\": 300"));
  EXPECT_NE(e.find("'dds.domain_id'"), std::string::npos) << e;
  e = error_of(with(kGood, "\"time_reference\": \"data\"", "\"time_reference\": \"gps\""));
  EXPECT_NE(e.find("'input.time_reference'"), std::string::npos) << e;
  e = error_of(with(kGood, "\"status_period_s\": 0.5", "\"status_period_s\": \"fast\""));
  EXPECT_NE(e.find("'status_period_s': expected a number"), std::string::npos) << e;
}

TEST(Config, RequiresEachRadarsSite) {
  std::string e = error_of(with(kGood, "\"site\": { \"lat_deg\": 47.0, \"lon_deg\": 8.0, \"height_m\": 500 }, ", ""));
  EXPECT_NE(e.find("'radars[0].site': required key is missing"), std::string::npos) << e;
  e = error_of(with(kGood, "\"height_m\": 500", "\"height\": 500"));
  EXPECT_NE(e.find("radars[0].site.height_m"), std::string::npos) << e;
  e = error_of(R"({ "radars": [] })");
  EXPECT_NE(e.find("'radars'"), std::string::npos) << e;
  e = error_of(with(kGood, "\"radars\": [ {", "\"radars\": [ { \"id\": 8, \"site\": { \"lat_deg\": 1, \"lon_deg\": 1, \"height_m\": 1 }, \"scan_period_s\": 4 }, {"));
  EXPECT_EQ(e, "");
  e = error_of(with(kGood, "\"radars\": [ {", "\"radars\": [ { \"id\": 7, \"site\": { \"lat_deg\": 1, \"lon_deg\": 1, \"height_m\": 1 }, \"scan_period_s\": 4 }, {"));
  EXPECT_NE(e.find("duplicate radar id 7"), std::string::npos) << e;
}

TEST(Config, RejectsBrokenJsonAndMissingFiles) {
  EXPECT_NE(error_of("{ \"radars\": [ ").find("not valid JSON"), std::string::npos);
  try {
    load_config("/nonexistent/radregd.json");
    FAIL() << "no error for a missing file";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/radregd.json: cannot open"), std::string::npos);
  }
}

TEST(Config, OldFlatFilterKeysAreAppliedWithAWarning) {
  const DaemonConfig c = load_config(write(with(kGood, "\"status_period_s\": 0.5", "\"status_period_s\": 0.5, \"filter\": { \"q_horizontal\": 3.5 }")));
  EXPECT_DOUBLE_EQ(c.restart.filter.cv.q_horizontal, 3.5);
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("'filter.q_horizontal' is deprecated, use 'filter.cv.q_horizontal'"), std::string::npos)
      << c.warnings[0];
  const DaemonConfig n = load_config(write(with(kGood, "\"status_period_s\": 0.5", "\"status_period_s\": 0.5, \"filter\": { \"cv\": { \"q_horizontal\": 3.5 } }")));
  EXPECT_DOUBLE_EQ(n.restart.filter.cv.q_horizontal, 3.5);
  EXPECT_TRUE(n.warnings.empty());
}

TEST(Config, EnumsAreParsedAtLoadTimeWithTheirChoicesInTheMessage) {
  std::string e = error_of(with(kGood, "\"status_period_s\": 0.5", "\"status_period_s\": 0.5, \"filter\": { \"model\": \"kalman\" }"));
  EXPECT_NE(e.find("'filter.model': must be one of \"ema-imm\", \"imm\", \"cv\", \"alpha-beta\", \"none\""), std::string::npos) << e;
  e = error_of(with(kGood, "\"window_s\": 600", "\"window_s\": 600, \"method\": \"best\""));
  EXPECT_NE(e.find("'bias.method': must be one of \"auto\""), std::string::npos) << e;
}

TEST(Config, ChangedKeysAreNamedWithWhenTheyApply) {
  const DaemonConfig a = load_config(write(kGood));
  DaemonConfig b = a;
  EXPECT_TRUE(changed_keys(a, b).empty());
  EXPECT_TRUE(a.restart == b.restart && a.live == b.live);
  b.restart.radars[0].site.lat_deg += 0.01;
  b.live.input.max_future_s = 5.0;
  b.restart.filter.ema_imm.p_stay = 0.9;
  const auto ch = changed_keys(a, b);
  ASSERT_EQ(ch.size(), 3u);
  EXPECT_EQ(ch[0].first, "filter.ema_imm.p_stay");
  EXPECT_EQ(ch[0].second, Apply::kRestart);
  EXPECT_EQ(ch[1].first, "input.max_future_s");
  EXPECT_EQ(ch[1].second, Apply::kLive);
  EXPECT_EQ(ch[2].first, "radars[0].site.lat_deg");
  EXPECT_FALSE(a.restart == b.restart);
  EXPECT_FALSE(a.live == b.live);
}

TEST(Config, EveryKeyIsDocumentedOnceWithItsDefault) {
  const auto keys = config_keys();
  std::set<std::string> seen;
  for (const auto& k : keys) {
    EXPECT_TRUE(seen.insert(k.key).second) << "documented twice: " << k.key;
    EXPECT_FALSE(k.doc.empty()) << k.key;
  }
  ASSERT_TRUE(seen.count("bias.window_s"));
  ASSERT_TRUE(seen.count("radars[].site.lat_deg"));
  for (const auto& k : keys) {
    if (k.key == "bias.window_s") {
      EXPECT_EQ(k.default_value, "1200");
      EXPECT_EQ(k.unit, "s");
      EXPECT_EQ(k.apply, Apply::kRestart);
    }
    if (k.key == "radars[].site.lat_deg") {
      EXPECT_TRUE(k.required);
    }
    if (k.key == "input.max_past_s") {
      EXPECT_EQ(k.apply, Apply::kLive);
    }
  }
}

TEST(Config, DuplicateKeysAndOverflowingNumbersNameTheKey) {
  std::string e = error_of(with(kGood, "\"lat_deg\": 47.0", "\"lat_deg\": 47.0, \"lat_deg\": 48.0"));
  EXPECT_NE(e.find("'radars[0].site.lat_deg': duplicate key"), std::string::npos) << e;
  e = error_of(with(kGood, "\"window_s\": 600", "\"window_s\": 1e400"));
  EXPECT_NE(e.find("radregd_test_"), std::string::npos) << e;
  EXPECT_NE(e.find("'bias.window_s'"), std::string::npos) << e;
}
