// Golden radreg-eval output for every bundled scenario (tests/data/scenarios): radreg-eval --json
// must give the stored output (tests/data/golden/<scenario>.json) field by field, within the
// tolerances below. A change of behaviour is a reviewed update of the golden files:
//   RADREG_UPDATE_GOLDEN=1 ctest --test-dir build -R GoldenEval
// rewrites them (then `git diff tests/data/golden` shows what changed, and the commit says why).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "json_tolerance.hpp"
#include "run_command.hpp"

namespace {

using radreg::test::FieldRule;

/// Timings and machine-dependent fields are not compared; everything else is.
const std::vector<FieldRule>& rules() {
  static const std::vector<FieldRule> r = {
      {"bias_seconds_per_100_tracks", true},
      {"seconds_per_estimate", true},
      {"plots", true},  // SVG file paths
  };
  return r;
}

class GoldenEval : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenEval, MatchesTheStoredOutput) {
  const std::string name = GetParam();
  const std::string scenario = std::string(RADREG_TEST_DATA) + "/scenarios/" + name + ".json";
  const std::string golden_path = std::string(RADREG_TEST_DATA) + "/golden/" + name + ".json";
  const std::string text = radreg::test::run_command(std::string(RADREG_EVAL) + " --scenario " + scenario + " --json 2>/dev/null");
  ASSERT_FALSE(text.empty()) << "radreg-eval failed on " << scenario;
  const nlohmann::json actual = nlohmann::json::parse(text);
  if (const char* u = std::getenv("RADREG_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    std::ofstream(golden_path) << actual.dump(1) << "\n";
    GTEST_SKIP() << "golden file rewritten: " << golden_path;
  }
  std::ifstream in(golden_path);
  ASSERT_TRUE(in) << "no golden file " << golden_path << " (RADREG_UPDATE_GOLDEN=1 writes it)";
  const nlohmann::json golden = nlohmann::json::parse(in);
  const auto diffs = radreg::test::json_differences(golden, actual, rules());
  std::ostringstream os;
  for (const auto& d : diffs) os << "  " << d << "\n";
  EXPECT_TRUE(diffs.empty()) << "radreg-eval output of " << name << " differs from " << golden_path << ":\n" << os.str();
}

INSTANTIATE_TEST_SUITE_P(BundledScenarios, GoldenEval,
                         ::testing::Values("e2e-short", "paper-s1", "paper-s2", "primary-polar"),
                         [](const auto& p) {
                           std::string n = p.param;
                           for (auto& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
