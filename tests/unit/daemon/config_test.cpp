#include "config.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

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
  EXPECT_EQ(c.instance, "t");
  EXPECT_EQ(c.dds.domain_id, 5);
  // relative paths are resolved against the config file's folder
  EXPECT_EQ(c.dds.profiles_file, ::testing::TempDir() + "p.xml");
  ASSERT_EQ(c.radars.size(), 1u);
  EXPECT_EQ(c.radars[0].id, 7u);
  EXPECT_DOUBLE_EQ(c.radars[0].scan_period_s, 6.0);
  EXPECT_DOUBLE_EQ(c.radars[0].nominal.range_sigma_m, 40.0);
  EXPECT_DOUBLE_EQ(c.radars[0].nominal.azimuth_sigma_deg, RadarConfig{}.nominal.azimuth_sigma_deg);
  EXPECT_EQ(c.input.time_reference, "data");
  EXPECT_DOUBLE_EQ(c.bias.window_s, 600.0);
  EXPECT_DOUBLE_EQ(c.bias.max_age_s, BiasConfig{}.max_age_s);
  EXPECT_DOUBLE_EQ(c.status_period_s, 0.5);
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
