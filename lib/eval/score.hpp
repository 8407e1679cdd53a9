// Scoring against a simulated scenario's truth: mean absolute errors in the radar's polar frame
// (the paper's Table 1 metrics) of the raw plots and of filtered tracks.
// "Against the truth" = the noiseless trajectory at the state's time (SimOutput::paths).
#pragma once

#include <map>
#include <vector>

#include "sim/simulator.hpp"
#include "types/track.hpp"

namespace radreg {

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

struct TrackScore {
  PolarMae raw;                ///< raw plots vs truth at their true time (all targets)
  PolarMae raw_coop, raw_noncoop;
  PolarMae filtered;           ///< filtered states vs truth at the state time (all targets)
  PolarMae filtered_coop, filtered_noncoop;
  PolarMae filtered_biased;    ///< filtered states that had a bias applied (bias_version > 0)
  PolarMae filtered_unbiased;  ///< filtered states before any bias was available
  std::size_t unmatched = 0;   ///< filtered states whose track number is not in the scenario
  /// Only states after `settle_s` of each track's first sample count (filter convergence).
  double settle_s = 0.0;
};

/// Scores filtered tracks (any order) against the scenario's truth, for the scenario's first
/// radar. Tracks are matched to flights by the radar track number of that radar's plots.
/// Only states at or after `t_from` count (e.g. a steady state after a warm-up).
TrackScore score_tracks(const SimOutput& sim, const std::vector<FilteredTrack>& tracks, double settle_s = 0.0,
                        Time t_from = 0.0);

/// Raw plot error only (the first radar's plots; false alarms, which have no target, are left out).
PolarMae score_raw(const SimOutput& sim);

}  // namespace radreg
