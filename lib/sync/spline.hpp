// Time alignment of an ADS-B track (method.md §1.2 step 4): a cubic spline through the track's
// positions, evaluated at radar time stamps, with its derivative as the velocity.
//
// Choices (documented because the paper only says "cubic spline"):
//   * End condition: NOT-A-KNOT (third derivative continuous at the second and the second-to-last
//     knot). Unlike a natural spline it forces no zero curvature at the ends, so it reproduces any
//     cubic polynomial exactly and has O(h^4) accuracy right up to the ends of the data, which is
//     where a real-time sync evaluates (the newest ADS-B is only a few seconds past the radar
//     time). Runs of 3 knots give the interpolating parabola, runs of 2 the straight line.
//   * Gaps: the knots are split into runs wherever two consecutive knots are more than
//     `max_gap_s` apart; each run is its own spline. Times inside a gap, before the first knot or
//     after the last have NO value (std::nullopt): the spline never bridges a gap and never
//     extrapolates. A run of a single knot has a value only at exactly its time, with no
//     velocity: it is reported as no value too (a position without a velocity is not a sync).
//   * Input in any order; samples whose times are within `duplicate_tolerance_s` of the first
//     sample of their group are merged into one knot (mean time, mean position).
// Each coordinate is splined independently (the three share the knots); frame and units are the
// caller's (radreg uses radar-local ENU metres and Time seconds, see types/samples.hpp).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "types/samples.hpp"

namespace radreg {

/// One position sample of a track: time (s, radreg Time) and position (m, caller's frame).
struct TimedPosition {
  Time time = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

/// Position and velocity of the spline at one time (same frame as the samples; m and m/s).
struct SplineState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
};

struct SplineConfig {
  /// Two consecutive knots further apart than this (s) are not bridged. ADS-B reports every
  /// 0.5-1 s; 10 s allows a few lost reports but not a coverage hole.
  double max_gap_s = 10.0;
  /// Samples closer in time than this (s) to the first of their group are one knot (averaged).
  double duplicate_tolerance_s = 1e-3;
};

/// Not-a-knot cubic spline of a 3-D track, split at gaps. Immutable once built; cheap to query
/// (binary search + one cubic per coordinate).
class TrackSpline {
 public:
  TrackSpline() = default;
  /// Builds the spline from samples in any order (copied, sorted, duplicates merged).
  explicit TrackSpline(std::span<const TimedPosition> samples, const SplineConfig& config = {});

  /// Position and velocity at t, or std::nullopt when t is outside every run of >= 2 knots
  /// (before the data, after it, or inside a gap longer than max_gap_s).
  std::optional<SplineState> at(Time t) const;
  /// True when at(t) has a value.
  bool covers(Time t) const;

  /// Number of knots after merging duplicates.
  std::size_t knot_count() const { return t_.size(); }
  /// Number of runs (pieces between gaps), including single-knot runs.
  std::size_t run_count() const { return runs_.size(); }
  /// Knot times after sorting and merging (s).
  const std::vector<double>& knot_times() const { return t_; }

 private:
  struct Run {
    std::size_t first = 0;  // index of the first knot of the run
    std::size_t last = 0;   // index of the last knot (inclusive)
  };
  void fit_run(const Run& run);

  std::vector<double> t_;               // knot times, sorted
  std::vector<Eigen::Vector3d> y_;      // knot positions
  std::vector<Eigen::Vector3d> m_;      // second derivatives at the knots (per coordinate)
  std::vector<Run> runs_;
};

/// One-shot evaluation: TrackSpline(samples, config).at(t), without building the object (no heap
/// allocation for up to 32 samples). For the sync of a flight at one radar time.
std::optional<SplineState> interpolate(std::span<const TimedPosition> samples, Time t,
                                       const SplineConfig& config = {});

}  // namespace radreg
