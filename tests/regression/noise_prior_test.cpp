// A wrong nominal accuracy stops mattering (issue 11 item 4): radreg-eval on e2e-short (a 15-min,
// 30-flight cut of paper-s2), once with full ADS-B and once with 80 % of the flights without
// ADS-B, with the configured nominal accuracy right, 3x too high and 3x too low. The filter's
// noise is learnt from the radar's own tracks (and the ADS-B pairs), so radreg's steady-state MAE
// on each axis stays within 1.05x of the run with the right prior, and the noise it ends with
// does not depend on the prior.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace {

using nlohmann::json;

std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[65536];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  if (pclose(p) != 0) return "";
  return out;
}

/// "Right": about what the ADS-B pairs learn on e2e-short (its noise is 50/100/100 m ENU).
constexpr double kRight[3] = {75.0, 0.05, 0.06};

/// radreg's report on e2e-short with the given non-cooperative share and prior factor.
json radreg_with_prior(double non_cooperative, double factor) {
  const std::string data = RADREG_TEST_DATA;
  json sc = json::parse(std::ifstream(data + "/scenarios/e2e-short.json"));
  sc["traffic"]["source"] = data + "/scenarios/" + sc["traffic"]["source"].get<std::string>();
  sc["traffic"]["non_cooperative_share"] = non_cooperative;
  sc["radar"]["nominal_accuracy"] = {{"range_sigma_m", kRight[0] * factor},
                                     {"azimuth_sigma_deg", kRight[1] * factor},
                                     {"elevation_sigma_deg", kRight[2] * factor}};
  const auto dir = std::filesystem::temp_directory_path() / ("radreg-noise-prior-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / ("e2e-" + std::to_string(non_cooperative) + "-" + std::to_string(factor) + ".json");
  std::ofstream(path) << sc.dump();
  const std::string text = run(std::string(RADREG_EVAL) + " --scenario " + path.string() + " --methods radreg --json 2>/dev/null");
  std::filesystem::remove(path);
  std::filesystem::remove(dir);  // once empty
  if (text.empty()) return {};
  return json::parse(text).at("methods").at("radreg");
}

class NoisePrior : public ::testing::TestWithParam<double> {};

TEST_P(NoisePrior, AWrongNominalAccuracyDoesNotMoveTheSteadyStateMae) {
  const double nc = GetParam();
  const json right = radreg_with_prior(nc, 1.0);
  ASSERT_FALSE(right.is_null()) << "radreg-eval failed";
  // the noise was learnt on every axis within two minutes
  EXPECT_EQ(right.at("noise").at("source").get<std::string>().find('n'), std::string::npos);
  EXPECT_GT(right.at("noise").at("learnt_after_s").get<double>(), 0.0);
  EXPECT_LT(right.at("noise").at("learnt_after_s").get<double>(), 120.0);
  for (const double f : {3.0, 1.0 / 3.0}) {
    const json wrong = radreg_with_prior(nc, f);
    ASSERT_FALSE(wrong.is_null()) << "radreg-eval failed";
    for (const char* axis : {"range_m", "azimuth_deg", "elevation_deg"}) {
      const double r = right.at("steady").at(axis).get<double>(), w = wrong.at("steady").at(axis).get<double>();
      EXPECT_LE(w, 1.05 * r) << axis << " with the prior x" << f << ": " << w << " vs " << r;
      // the noise the filter ends with is the data's, not the prior's
      const double nr = right.at("noise").at("used").at(axis).get<double>();
      const double nw = wrong.at("noise").at("used").at(axis).get<double>();
      EXPECT_NEAR(nw / nr, 1.0, 0.02) << axis << " with the prior x" << f;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(E2eShort, NoisePrior, ::testing::Values(0.0, 0.8), [](const auto& p) {
  return p.param == 0.0 ? std::string("FullAdsb") : std::string("FewAdsb");
});

}  // namespace
