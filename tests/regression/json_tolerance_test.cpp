#include <gtest/gtest.h>

#include "json_tolerance.hpp"

namespace {

using radreg::test::FieldRule;
using radreg::test::json_differences;
using nlohmann::json;

TEST(JsonTolerance, EqualDocumentsAgree) {
  const json g = {{"a", 1.5}, {"b", {{"c", "x"}, {"d", {1, 2, 3}}}}};
  EXPECT_TRUE(json_differences(g, g, {}).empty());
}

TEST(JsonTolerance, ANumberOutsideItsToleranceIsReportedWithItsPath) {
  const json g = {{"m", {{"range_m", 54.6}}}};
  const json a = {{"m", {{"range_m", 54.7}}}};
  const auto d = json_differences(g, a, {});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].find("m.range_m"), std::string::npos);
  EXPECT_TRUE(json_differences(g, a, {{"range_m", false, 0.2, 0.0}}).empty());
}

TEST(JsonTolerance, IgnoredFieldsNewKeysAndArrayLengths) {
  const json g = {{"t", {{"seconds", 1.0}}}, {"v", {1, 2}}};
  json a = g;
  a["t"]["seconds"] = 9.0;
  EXPECT_TRUE(json_differences(g, a, {{"seconds", true}}).empty());
  a["extra"] = 1;
  EXPECT_EQ(json_differences(g, a, {{"seconds", true}}).size(), 1u);
  a.erase("extra");
  a["v"].push_back(3);
  EXPECT_EQ(json_differences(g, a, {{"seconds", true}}).size(), 1u);
}

TEST(JsonTolerance, StringsAndTypesCompareExactly) {
  EXPECT_EQ(json_differences(json{{"s", "auto:rigid"}}, json{{"s", "auto:polar"}}, {}).size(), 1u);
  EXPECT_EQ(json_differences(json{{"s", 1}}, json{{"s", "1"}}, {}).size(), 1u);
}

}  // namespace
