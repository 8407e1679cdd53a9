// radreg-eval's report of one radar: every method's accuracy (whole run and steady state), its
// tracking (SIAP, GOSPA), the association it published, its bias against the truth, built as
// JSON (keys: tools/eval/README.md) and printed as text from that same JSON.
#pragma once

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

#include "offline.hpp"

namespace radreg::eval {

struct MethodResult {
  Method method;
  OfflineRun run;      ///< empty for "raw"
  bool from_recording = false;
};

struct ReportOptions {
  std::string plots_dir;  ///< non-empty: the error model's SVG pictures go there
  std::string title;
};

/// The report of radar `radar` (the JSON object of one radar).
nlohmann::json radar_report(const Scenario& sc, const SimOutput& sim, std::size_t radar,
                            const std::vector<MethodResult>& results, const ReportOptions& options);

/// The text tables of one radar's report.
void print_radar_report(const nlohmann::json& r, std::ostream& out);

/// Cross-radar consistency: for each pair of radars, the mean and median distance (m, ECEF)
/// between the two radars' pictures of the same aircraft, before correction (raw plots, time
/// aligned with the truth's velocity) and after (`method`'s states, aligned with their own
/// velocity), over aircraft both see at times within a scan of each other.
nlohmann::json cross_radar(const SimOutput& sim, const std::vector<std::vector<MethodResult>>& per_radar,
                           const std::string& method);
void print_cross_radar(const nlohmann::json& j, std::ostream& out);

}  // namespace radreg::eval
