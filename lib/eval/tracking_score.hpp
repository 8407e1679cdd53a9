// Scoring the tracking, not only the registration: the SIAP measures and GOSPA of one radar's
// published tracks against the scenario's truth.
//
// The evaluation grid: one timestamp per scan period, from the radar's first plot to its last.
// At a timestamp t:
//   * truths  J(t): the scenario's real flights (not ghosts) in the radar's coverage at t (slant
//     range <= max_range, elevation >= 0), from their first plot by this radar to coast_scans
//     scans after their last, as long as a track coasts (a flight the radar never saw is not
//     expected to be tracked);
//   * tracks  N(t): the published tracks with a state in (t − coast_scans·T, t], their latest state
//     there (a track is shown, coasting, through missed detections, as a display shows it); a
//     track on an aircraft whose recorded trajectory has ended by t is left out (truth unknown);
//   * a track is assigned to the truth its latest state is attributed to (ScoredState::truth: the
//     flight of the plot that made the state; offline the evaluator knows it exactly); a track
//     fed by a false plot is assigned to none.
// SIAP (Votruba et al. 2001, as Stone Soup's SIAPMetrics computes them, summed over the grid):
//   completeness C = Σ JT / Σ J (truths with a track), ambiguity A = Σ NA / Σ JT (tracks per tracked
//   truth), spuriousness S = Σ (N − NA) / Σ N, positional accuracy PA = Σ |state − truth at the
//   state's time| / Σ NA (3-D, metres), velocity accuracy likewise (m/s), longest track segment
//   LS = Σ_j TL_j / Σ_j T_j (TL_j: longest run of timestamps with the same track on truth j),
//   track-number changes: the switches of truth j's track number over its run (a truth tracked by
//   several tracks keeps its current one while it lasts), per truth ever tracked and per hour.
// GOSPA (Rahmathullah, García-Fernández, Svensson 2017), α = 2: at each timestamp, truths against
// the tracks' states extrapolated to t with their velocity, Euclidean 3-D distance with cut-off c
// and order p (TrackingScoreConfig), optimal assignment per cluster of objects within c of each
// other (Hungarian); its mean over the grid, and its three parts (localisation: Σ d^p of the
// pairs closer than c; missed and false: c^p/2 per object) averaged over the grid and reported
// as metres, (mean part)^(1/p).
// Also: false tracks (tracks with more than half of their states from false plots), and the
// initiation delay (first published state of a truth − its first plot by this radar).
#pragma once

#include <cstddef>
#include <vector>

#include "eval/score.hpp"
#include "sim/simulator.hpp"
#include "types/samples.hpp"

namespace radreg {

struct TrackingScoreConfig {
  double gospa_c_m = 2000.0;  ///< GOSPA cut-off distance
  double gospa_p = 2.0;       ///< GOSPA order (α = 2)
  double coast_scans = 2.5;   ///< a track exists this many scans after its latest state (missed detections)
};

struct TrackingScore {
  std::size_t timestamps = 0;
  std::size_t truths = 0;             ///< real flights this radar saw
  std::size_t truths_tracked = 0;     ///< ... that had a published track at some timestamp
  std::size_t tracks = 0;             ///< distinct published track numbers
  double completeness = 0.0, ambiguity = 0.0, spuriousness = 0.0;
  double positional_accuracy_m = 0.0, velocity_accuracy_mps = 0.0;
  double longest_segment = 0.0;
  std::size_t track_number_changes = 0;
  double track_number_changes_per_truth = 0.0;
  double track_number_changes_per_hour = 0.0;  ///< per hour of truth tracked
  std::size_t false_tracks = 0;
  double gospa_m = 0.0, gospa_localisation_m = 0.0, gospa_missed_m = 0.0, gospa_false_m = 0.0;
  double initiation_delay_mean_s = 0.0, initiation_delay_median_s = 0.0, initiation_delay_max_s = 0.0;
  std::size_t initiated = 0;          ///< truths with an initiation delay (published at least once)
  TrackingScoreConfig config;
};

/// Scores the published states of radar `radar` of `sim` (any order).
TrackingScore score_tracking(const SimOutput& sim, std::size_t radar, const std::vector<ScoredState>& states,
                             const TrackingScoreConfig& cfg = {});

/// Minimum-cost assignment of rows to columns (Hungarian, O(n²m)): assignment[i] = the column of
/// row i, or -1 when there are more rows than columns and i is left out. `cost` is rows × cols.
std::vector<int> min_cost_assignment(const std::vector<std::vector<double>>& cost);

}  // namespace radreg
