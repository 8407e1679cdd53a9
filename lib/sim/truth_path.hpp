// The truth of one simulated flight: a natural cubic spline per axis of its trajectory points in
// one radar's ENU frame (the scenario's first radar), either through the points (traffic.
// truth_tolerance_m = 0) or Reinsch's smoothing spline whose RMS 3-D distance to the points is the
// tolerance (sync/smoothing_spline.hpp). ADS-B and plots are drawn from it and scored against it.
// The spline is frame-independent (the smoothing criterion is invariant under rigid motions), so
// position(frame, t) in another radar's frame is the same curve, converted through ECEF.
#pragma once

#include <vector>

#include "geo/frames.hpp"
#include "sim/trajectory.hpp"
#include "sync/smoothing_spline.hpp"

namespace radreg {

class TruthPath {
 public:
  TruthPath() = default;
  /// The truth of `flight` (points sorted by time, strictly increasing) in `frame`'s ENU.
  TruthPath(const RadarFrame& frame, const Flight& flight, double tolerance_m = 0.0);
  /// The truth through ENU points (m, in `frame`) at times `t` (s, strictly increasing).
  TruthPath(const RadarFrame& frame, std::vector<double> t, std::vector<Vec3> enu, double tolerance_m = 0.0);

  Time t_begin() const { return spline_.t.empty() ? 0.0 : spline_.t.front(); }
  Time t_end() const { return spline_.t.empty() ? 0.0 : spline_.t.back(); }
  bool covers(Time t) const { return !spline_.t.empty() && t >= spline_.t.front() && t <= spline_.t.back(); }

  /// Position (m) and velocity (m/s) in frame()'s ENU; require covers(t).
  Vec3 position(Time t) const { return spline_.position(t); }
  Vec3 velocity(Time t) const { return spline_.velocity(t); }
  Vec3 acceleration(Time t) const { return spline_.acceleration(t); }  ///< m/s²
  /// The same in another radar's ENU frame (identical to position(t) when its site is frame()'s).
  Vec3 position(const RadarFrame& frame, Time t) const;
  Vec3 velocity(const RadarFrame& frame, Time t) const;
  /// WGS-84 position at t.
  Geodetic geodetic(Time t) const { return frame_.enu_to_geodetic(position(t)); }

  /// The frame of the spline (the scenario's first radar).
  const RadarFrame& frame() const { return frame_; }
  /// The truth itself: knot times, smoothed knot values and second derivatives (frame()'s ENU).
  const CubicSpline3& spline() const { return spline_; }
  /// The flight's source points in frame()'s ENU (m), at spline().t.
  const std::vector<Vec3>& source_points() const { return source_; }
  double tolerance_m() const { return tolerance_m_; }
  /// The smoothing weight found (s³; 0: interpolating; +inf: the least-squares line).
  double smoothing_weight() const { return lambda_; }
  /// RMS 3-D distance between the truth and the source points (m).
  double rms_residual_m() const { return rms_m_; }

 private:
  RadarFrame frame_{Geodetic{}};
  CubicSpline3 spline_;
  std::vector<Vec3> source_;
  double tolerance_m_ = 0.0, lambda_ = 0.0, rms_m_ = 0.0;
};

}  // namespace radreg
