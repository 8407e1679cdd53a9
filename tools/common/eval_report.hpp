// radreg-eval's association and error-model report: runs the association offline over a
// simulated scenario (associate_recording, the Associator fed in time order), scores it against
// the truth (eval/association_score.hpp), fits the Gaussian mixtures to the raw residuals
// radar − ADS-B of the associated pairs (eval/error_model_report.hpp), and writes the results as
// a text table, as JSON (keys in tools/eval/SCHEMA.md: "association" and "error_model") and, on
// request, as SVG pictures: per axis (range, azimuth, elevation) the residual histogram with the
// fitted mixture pdf and its weighted components over it (the paper's Fig. 1).
//
// Usage from a tool:
//   nlohmann::json j;
//   add_association_report(scenario, sim, j, std::cout, plots_dir);  // plots_dir "" = no files
//
// SVG: hand-written SVG 1.1, no dependency; one file per axis named error_<axis>.svg in the
// directory (created if missing). The document starts with "<svg", every histogram bar is one
// <rect class="bar" .../>, the mixture is <polyline class="mixture"/>, component k is
// <polyline class="component"/>.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "association/associator.hpp"
#include "eval/association_score.hpp"
#include "eval/error_model_report.hpp"
#include "sim/scenario.hpp"
#include "sim/simulator.hpp"

namespace radreg {

/// A 24-bit address as six hex digits.
std::string hex24(Icao24 a);

struct EvalReportOptions {
  /// Associator configuration; default: AssociatorConfig{} with the gate's scan period set to
  /// the scenario radar's (what radregd does for a radar with default settings).
  std::optional<AssociatorConfig> associator;
  /// Scoring; gate_window_s and min_plots are taken from the associator's configuration (scan
  /// period, TMP min_votes) unless `score` is given.
  std::optional<AssociationScoreConfig> score;
  ErrorModelReportConfig error_model;
  std::string plots_dir;   ///< non-empty: write error_<axis>.svg there
  std::string title;       ///< picture titles start with this (default: the scenario's name)
};

struct EvalReport {
  std::string scenario;
  AssociatorConfig associator;
  AssociationScoreConfig score_config;
  RecordingAssociation association;
  AssociationScore score;
  ErrorModelReport error_model;
  std::vector<std::string> plot_files;  ///< SVG files written (empty when none)
};

/// Runs association, scoring and the mixture fits (and writes the pictures if plots_dir is set).
/// Throws std::runtime_error if a picture cannot be written.
EvalReport run_eval_report(const Scenario& scenario, const SimOutput& sim,
                           const EvalReportOptions& options = {});

/// The "association" object of tools/eval/SCHEMA.md.
nlohmann::json association_json(const EvalReport& r);
/// The "error_model" object of tools/eval/SCHEMA.md.
nlohmann::json error_model_json(const EvalReport& r);
nlohmann::json error_model_json(const ErrorModelReport& e, const std::vector<std::string>& plot_files);
/// The mixture table per axis (and the pictures written).
void print_error_model(const ErrorModelReport& e, const std::vector<std::string>& plot_files, std::ostream& out);
/// The text tables (association scores, then the mixture per axis).
void print_eval_report(const EvalReport& r, std::ostream& out);

/// One SVG picture: histogram of `axis`, the mixture pdf and its components (pure: returns text).
std::string error_model_svg(const AxisErrorModel& axis, const std::string& title);
/// Writes error_range.svg, error_azimuth.svg and error_elevation.svg into dir (created if
/// missing); returns the paths. Throws std::runtime_error on an I/O error.
std::vector<std::string> write_error_model_svgs(const ErrorModelReport& report,
                                                const std::string& dir, const std::string& title);

/// All of the above for radreg-eval: runs the report, sets j["association"] and
/// j["error_model"], prints the tables to `text`, writes the pictures when plots_dir is
/// non-empty (their paths are listed in j["error_model"]["plots"] and printed). Returns the report.
EvalReport add_association_report(const Scenario& scenario, const SimOutput& sim, nlohmann::json& j,
                                  std::ostream& text, const std::string& plots_dir,
                                  EvalReportOptions options = {});

}  // namespace radreg
