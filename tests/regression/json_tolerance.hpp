// Comparing a JSON document with a golden one, field by field, with per-field tolerances (the
// regression habit of gpsd: a captured output is the reference, a change is a reviewed update).
//
// Rules, by the key path of a field ("methods.radreg.steady.range_m", arrays as "[3]"):
//   * a rule whose pattern is a suffix of the path applies (the longest matching pattern wins);
//   * kIgnore: the field is not compared (timings, file paths);
//   * kNumber: |actual − golden| ≤ abs + rel·|golden|;
//   * without a rule: numbers with the default tolerance, strings, booleans and null exactly;
//   * objects must have the same keys and arrays the same length (a new or missing key is a
//     difference: the golden must be updated on purpose).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace radreg::test {

struct FieldRule {
  std::string suffix;  ///< matched against the end of the key path
  bool ignore = false;
  double abs = 1e-9;
  double rel = 1e-6;
};

/// Differences of `actual` from `golden`, one line each ("path: golden X, actual Y"); empty when
/// they agree. At most `max_lines` lines (then a count of the rest).
std::vector<std::string> json_differences(const nlohmann::json& golden, const nlohmann::json& actual,
                                          const std::vector<FieldRule>& rules, std::size_t max_lines = 40);

}  // namespace radreg::test
