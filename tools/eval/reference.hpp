// radreg-eval's yardsticks for the filter (issue 12): `reference`, a textbook IMM given what no
// deployed filter has — the true bias, the scenario's exact measurement noise, the plot-to-flight
// truth and process noise grid-tuned against this scenario's truth — and `smoother`, a fixed-
// interval RTS smoother (tracking/rts.hpp) of a CV filter tuned the same way, the offline lower
// bound. Neither runs through the engine: they are judged on the same scoring (eval/score.hpp,
// the same settle time and steady window) but on their own tracks, one per flight.
//
// Tracks: the radar's plots of each flight (false alarms left out), bias removed with the true
// bias at the plot's true time (as the oracle), in corrected-time order; a gap of more than
// 5 scan periods starts a new track. A state is published at every plot.
// Measurement noise: the scenario's radar_error. Polar radars: σ_r, σ_az, σ_el through the
// converted-measurement covariance (tracking/measurement.hpp); Cartesian radars (the paper's
// model, measured = R·true + t + N(0, diag σ²)): the corrected plot's noise is Rᵀ·N, covariance
// Rᵀ diag(σ²) R in ENU (full, not polar). 2-D radars and radars without a stated error: no
// reference (no states; `available` false in the JSON).
//
// reference: Blom–Bar-Shalom IMM (tracking/imm.hpp) of two constant-velocity models, "CV low q"
// and "CV high q" (CWNA; each model's vertical q = its horizontal q × a vertical ratio), π with
// p_stay on the diagonal per update, uniform prior. (q_low, q_high, vertical_ratio, p_stay) from
// the grid kReferenceQLow × kReferenceQHigh × kVerticalRatio × kReferencePStay (4 × 4 × 4 × 2),
// chosen by the steady-state score Σ_axis MAE_axis / raw MAE_axis (range, azimuth, elevation;
// the raw plots' steady MAE of the same radar): the run with the lowest score is the reference's
// states. Other model sets were tried on paper-s2, primary-polar and primary-clutter: adding
// coordinated turns at ±2 °/s (q_high) did not help (range/azimuth within 1 %, elevation 3–5 %
// worse), p_stay 0.8 was worse on range and azimuth.
// smoother: CV Kalman (tracking/rts.hpp cv_forward) with q over kSmootherQ × kVerticalRatio, then
// rts_smooth; the (q, vertical_ratio) whose smoothed states score lowest is chosen; the forward
// filter's steady MAE at that point is reported too.
#pragma once

#include <string>
#include <vector>

#include "eval/score.hpp"
#include "sim/simulator.hpp"

namespace radreg::eval {

inline constexpr double kReferenceQLow[] = {0.0003, 0.003, 0.03, 0.3};      ///< horizontal q of CV low, m²/s³
inline constexpr double kReferenceQHigh[] = {10.0, 100.0, 1000.0, 10000.0};  ///< horizontal q of CV high, m²/s³
/// Vertical q of each model = its horizontal q × this ratio (aircraft accelerate far less up).
inline constexpr double kVerticalRatio[] = {0.0001, 0.001, 0.01, 0.1};
inline constexpr double kReferencePStay[] = {0.95, 0.99};  ///< diagonal of π, per update
inline constexpr double kSmootherQ[] = {1.0, 3.0, 10.0, 30.0, 100.0, 300.0};  ///< horizontal, m²/s³

/// One point of a tuning grid and its steady-state score.
struct TuningPoint {
  std::vector<double> q;  ///< the point (reference: q_low, q_high, vertical_ratio, p_stay; smoother: q, vertical_ratio)
  PolarMae steady;
  double score = 0.0;
};

/// What a tuned yardstick chose (stored in OfflineRun, reported under methods.<name>.tuning).
struct Tuning {
  bool available = false;
  std::string why_not;           ///< when not available
  std::string model;             ///< the filter, in words
  std::vector<std::string> q_names;
  std::vector<double> chosen;    ///< the chosen q's, same order as q_names
  bool chosen_at_grid_edge = false;
  std::vector<TuningPoint> grid;
  PolarMae filter_steady;        ///< smoother only: the forward CV filter at the chosen q
  std::size_t tracks = 0;
};

struct TunedRun {
  std::vector<ScoredState> states;
  Tuning tuning;
};

/// `reference` on radar `radar`: the grid-tuned IMM, scored from t_from (the steady window's
/// start; 0: the whole run) with `settle_s` per track.
TunedRun run_reference(const SimOutput& sim, std::size_t radar, double settle_s, Time t_from);
/// `smoother` on the same tracks.
TunedRun run_smoother(const SimOutput& sim, std::size_t radar, double settle_s, Time t_from);

}  // namespace radreg::eval
