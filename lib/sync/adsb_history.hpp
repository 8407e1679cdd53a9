// Recent ADS-B history of every flight, in one radar's local ENU frame, and the time sync of a
// flight to a radar time stamp (a local not-a-knot spline, sync/spline.hpp).
//
// Memory is bounded: points older than `retention_s` before the newest report are dropped (each
// flight is trimmed when it reports; flights that stopped reporting are swept periodically).
// Pure computation: the caller feeds reports, nothing here reads a clock.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "geo/frames.hpp"
#include "sync/spline.hpp"
#include "types/samples.hpp"

namespace radreg {

/// One ADS-B report converted into the radar's frame.
struct AdsbPoint {
  Icao24 icao24 = 0;
  Time time = 0.0;                                  ///< time of applicability, s
  Eigen::Vector3d enu_m = Eigen::Vector3d::Zero();  ///< position in radar-local ENU, m
  double height_m = 0.0;        ///< geometric height above the WGS-84 ellipsoid, m
  double baro_height_m = kNaN;  ///< barometric (pressure) altitude, m; NaN when not reported
};

struct AdsbHistoryConfig {
  /// Points older than (newest report time - retention_s) are dropped. <= 0 keeps everything
  /// (offline use over a whole recording).
  double retention_s = 300.0;
  /// Spline rules used by sync() (gap limit, duplicate merging).
  SplineConfig spline;
  /// sync() fits the spline to at most this many knots on each side of the requested time: a
  /// cubic spline's dependence on a knot decays by ~(2 - sqrt 3) ≈ 0.27 per interval, so 5 knots
  /// each side give the global spline's value to ~1e-3 of the end-condition term, at a fixed
  /// cost per sync.
  std::size_t sync_knots_each_side = 5;
};

class AdsbHistory {
 public:
  explicit AdsbHistory(const RadarFrame& frame, AdsbHistoryConfig config = {});

  /// Converts a report into the radar frame, stores it (in time order per flight; late reports
  /// are inserted in place) and returns the stored point. Reports with non-finite position or
  /// time are rejected (std::nullopt).
  std::optional<AdsbPoint> add(const AdsbReport& report);
  /// Stores an already converted point.
  void add(const AdsbPoint& point);

  /// Position and velocity (ENU, m and m/s) of flight `icao24` at time t from the spline of its
  /// knots around t; std::nullopt when the flight is unknown or t is not covered (gap longer than
  /// spline.max_gap_s, before its first or after its last report). Only knots with
  /// time <= max_knot_time are used (default: all), so a caller can make the result independent
  /// of reports that arrived later than it needs.
  std::optional<SplineState> sync(Icao24 icao24, Time t,
                                  Time max_knot_time = std::numeric_limits<double>::infinity()) const;

  /// Points of one flight in time order (empty when unknown). Valid until the next add/prune.
  std::span<const AdsbPoint> points(Icao24 icao24) const;
  /// Points of one flight with t0 <= time <= t1.
  std::span<const AdsbPoint> points(Icao24 icao24, Time t0, Time t1) const;
  /// Flights currently held, sorted.
  std::vector<Icao24> flights() const;

  /// Drops every point with time < cutoff (flights left empty are forgotten).
  void prune(Time cutoff);

  /// Newest report time seen (-inf before the first report).
  Time latest_time() const { return latest_; }
  std::size_t flight_count() const { return flights_.size(); }
  std::size_t point_count() const;
  const RadarFrame& frame() const { return frame_; }
  const AdsbHistoryConfig& config() const { return config_; }

 private:
  struct Flight {
    std::vector<AdsbPoint> pts;  // sorted by time from index head on
    std::size_t head = 0;
    std::span<const AdsbPoint> live() const { return {pts.data() + head, pts.size() - head}; }
    void trim(Time cutoff);
  };

  RadarFrame frame_;
  AdsbHistoryConfig config_;
  std::unordered_map<Icao24, Flight> flights_;
  Time latest_ = -std::numeric_limits<double>::infinity();
  Time last_sweep_ = -std::numeric_limits<double>::infinity();
};

}  // namespace radreg
