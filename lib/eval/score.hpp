// Scoring against a simulated scenario's truth: mean absolute errors in the radar's polar frame
// (the paper's Table 1 metrics) of the raw plots and of published track states, for one radar.
// "Against the truth" = the noiseless trajectory at the state's time (SimOutput::paths), in that
// radar's frame, straight-line geometry (a refracted radar's states are scored against where the
// aircraft really is).
//
// Which truth a state is scored against: its attribution (ScoredState::truth). Offline, the
// evaluator knows the flight of the plot that made the state; for a recording of a live radregd
// attribute_by_distance() takes the nearest truth within a distance.
#pragma once

#include <cstddef>
#include <vector>

#include "sim/simulator.hpp"
#include "types/track.hpp"

namespace radreg {

inline constexpr std::size_t kNoTruth = static_cast<std::size_t>(-1);

/// One published track state with its truth attribution.
struct ScoredState {
  TrackNumber track = 0;
  Time time = 0.0;
  Vec3 enu_m = Vec3::Zero();       ///< the radar's ENU frame
  Vec3 vel_enu_mps = Vec3::Zero();
  std::size_t truth = kNoTruth;    ///< index into SimOutput::flights, kNoTruth for a false plot
  std::uint32_t bias_version = 0;  ///< the bias applied (0: none yet)
  bool associated = false;         ///< the state's track was associated with an ADS-B flight
  Icao24 icao24 = 0;               ///< ... that flight
};

struct PolarMae {
  double range_m = 0.0;
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;
  std::size_t n = 0;
};

struct Accumulator {
  double r = 0, a = 0, e = 0;
  std::size_t n = 0;
  void add(const Polar& est, const Polar& truth);
  PolarMae mae() const;
};

struct MaeScore {
  PolarMae all, cooperative, non_cooperative;
  PolarMae biased;    ///< states that had a bias applied (bias_version > 0)
  PolarMae unbiased;  ///< states before any bias was available
  std::size_t false_states = 0;  ///< states attributed to no truth (false plots): not scored
  double settle_s = 0.0;
};

/// MAE of the states of radar `radar` (any order) against their truths. Only states at least
/// `settle_s` after their track's first state (filter convergence) and at or after `t_from` count.
MaeScore score_states(const SimOutput& sim, std::size_t radar, const std::vector<ScoredState>& states,
                      double settle_s = 0.0, Time t_from = 0.0);

/// MAE of the radar's plots at or after `t_from` against the truth at their true time (false
/// alarms, which have no target, are left out), all / cooperative / non-cooperative.
MaeScore score_raw(const SimOutput& sim, std::size_t radar, Time t_from = 0.0);

/// States of a recording attributed to the truth nearest (3-D, in the radar's frame) at the
/// state's time, when within max_distance_m; else kNoTruth.
std::vector<ScoredState> attribute_by_distance(const SimOutput& sim, std::size_t radar,
                                               const std::vector<FilteredTrack>& tracks, double max_distance_m);

}  // namespace radreg
