// The field scenarios' acceptance figures (issue "Field input", Done when): radreg-eval on the
// bundled primary-clutter, modes-faulty-adsb and multi-radar scenarios (one seed each; the
// closing notes give the other seeds), every radar's section:
//   SIAP completeness >= 0.95 and spuriousness <= 0.02 over confirmed tracks; track-number changes
//   <= 0.05 per true track where the radar renumbers (track_numbers "unstable"); association
//   precision >= 99.5 % (per published (track, flight) pair) and per-track recall >= 98 %;
//   radreg's steady-state MAE on each axis <= 1.05x the oracle's (same tracker, true bias);
//   ADS-B integrity (issue 13): fault-detection recall 100 % of the faulty flights that would bias
//   and precision >= 90 %, healthy flights' pairs left out <= 1 %.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"

namespace {

using nlohmann::json;

class FieldAcceptance : public ::testing::TestWithParam<std::string> {};

TEST_P(FieldAcceptance, MeetsTheFieldFigures) {
  const std::string scenario = std::string(RADREG_TEST_DATA) + "/scenarios/" + GetParam() + ".json";
  const std::string text = radreg::test::run_command(std::string(RADREG_EVAL) + " --scenario " + scenario +
                                                     " --methods radreg,oracle --json 2>/dev/null");
  ASSERT_FALSE(text.empty()) << "radreg-eval failed on " << scenario;
  const json out = json::parse(text);
  std::ifstream in(scenario);
  const json sc = json::parse(in);
  // one radar: the top level is its section; several: one section per radar
  std::vector<json> sections;
  if (out.contains("radars") && out["radars"].is_array() && !out["radars"].empty() && out["radars"][0].contains("methods"))
    for (const auto& r : out["radars"]) sections.push_back(r);
  else
    sections.push_back(out);
  auto renumbers = [&](std::size_t i) {
    const json& radars = sc.contains("radars") ? sc["radars"] : json::array({sc["radar"]});
    const json& r = radars.at(i);
    return r.contains("track_numbers") && r["track_numbers"] == "unstable";
  };
  for (std::size_t i = 0; i < sections.size(); ++i) {
    SCOPED_TRACE("radar section " + std::to_string(i));
    const json& m = sections[i]["methods"]["radreg"];
    const json& t = m["tracking"];
    EXPECT_GE(t["completeness"].get<double>(), 0.95);
    EXPECT_LE(t["spuriousness"].get<double>(), 0.02);
    EXPECT_EQ(t["false_tracks"].get<int>(), 0);
    if (renumbers(i)) {
      EXPECT_LE(t["track_number_changes_per_truth"].get<double>(), 0.05);
    }
    const json& a = m["association"]["per_track"];
    EXPECT_GE(a["precision"].get<double>(), 0.995) << m["association"]["wrong_pairs"].dump();
    EXPECT_GE(a["recall"].get<double>(), 0.98);
    EXPECT_EQ(m["association"]["false_tracks_associated"].get<int>(), 0);
    for (const char* axis : {"range", "azimuth", "elevation"}) EXPECT_LE(m["steady_ratio_to_oracle"][axis].get<double>(), 1.05) << axis;
    // ADS-B integrity (issue 13): every faulty flight with pairs enough to bias is left out, few
    // healthy ones are, and healthy flights lose at most 1 % of their pairs
    const json& g = m["integrity"];
    if (sc.contains("adsb_faults") && g["faulty_would_bias"].get<int>() > 0) {
      EXPECT_EQ(g["recall"].get<double>(), 1.0) << g["faults"].dump();
      EXPECT_GE(g["precision"].get<double>(), 0.9) << g["healthy_excluded"].dump();
    }
    EXPECT_LE(g["healthy_pairs_excluded_share"].get<double>(), 0.01) << g["healthy_excluded"].dump();
  }
}

INSTANTIATE_TEST_SUITE_P(FieldScenarios, FieldAcceptance,
                         ::testing::Values("primary-clutter", "modes-faulty-adsb", "multi-radar"), [](const auto& p) {
                           std::string n = p.param;
                           for (auto& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
