// The scenario simulator (shared/docs/scenarios.md): from real trajectories and a scenario, the
// radar plots and ADS-B reports a deployed radreg would receive, plus the truth for scoring.
// Deterministic: the same scenario, seed and trajectories give the same samples, bit for bit.
//
// Choices the format leaves open (documented here, and in tools/README.md):
//   * The truth is the trajectory file's points in the radar's ENU frame, interpolated by a
//     natural cubic spline per axis (only points inside the scenario's time slice are used).
//   * The antenna points north at traffic.start_unix_s and turns clockwise at 360°/scan_period.
//     A target is seen when the beam passes its (true) azimuth, solved by fixed-point iteration.
//   * Coverage: slant range <= max_range_m and elevation >= 0 (line of sight above the horizon).
//     "Time in coverage" for max_tracks is the total length of trajectory intervals whose two
//     ends are both covered; ties are broken by (icao24, callsign, start time).
//   * Each simulated flight has the radar track number 1000 + (a seeded permutation of 0..N-1).
//     Plots carry it (the radar's own tracker); no Mode C (the format has no key for it).
//   * Non-cooperative flights: round(share × N) of the selected flights, drawn from the seed.
//   * ADS-B error: N(0, horizontal_sigma²) on east and north at the aircraft, N(0, vertical²) on
//     height. ADS-B reports every adsb_period_s on the grid start + k·period, over the flight's
//     span inside the slice (ADS-B ground stations are not limited to the radar's coverage).
#pragma once

#include <vector>

#include "geo/frames.hpp"
#include "sim/scenario.hpp"
#include "sim/trajectory.hpp"
#include "types/bias.hpp"

namespace radreg {

struct SimFlight {
  Icao24 icao24 = 0;
  std::string callsign;
  TrackNumber track_number = 0;  ///< the radar's track number for this flight
  bool cooperative = true;       ///< false: sends no ADS-B (the radar still sees it)
  double time_in_coverage_s = 0.0;
};

/// A radar plot with its truth.
struct SimPlot {
  RadarPlot plot;         ///< what goes on DDS
  std::size_t flight = 0; ///< index into SimOutput::flights
  Time true_time = 0.0;   ///< when the beam actually passed the target
  Vec3 true_enu;          ///< noiseless position at true_time, radar ENU, m
  Polar true_polar;       ///< noiseless measurement at true_time
};

struct SimAdsb {
  AdsbReport report;
  std::size_t flight = 0;
};

/// The truth of one flight at any time inside its span (natural cubic spline in radar ENU).
class TruthPath {
 public:
  TruthPath() = default;
  TruthPath(const RadarFrame& frame, const Flight& flight);
  Time t_begin() const { return t_.empty() ? 0.0 : t_.front(); }
  Time t_end() const { return t_.empty() ? 0.0 : t_.back(); }
  bool covers(Time t) const { return !t_.empty() && t >= t_.front() && t <= t_.back(); }
  Vec3 position(Time t) const;  ///< requires covers(t)
  Vec3 velocity(Time t) const;  ///< m/s, requires covers(t)

 private:
  std::vector<double> t_;
  std::vector<Vec3> p_, m_;  // knots and second derivatives
};

struct SimOutput {
  std::vector<SimFlight> flights;
  std::vector<TruthPath> paths; ///< truth of flights[i], for scoring at any time
  std::vector<SimPlot> plots;  ///< sorted by reported time
  std::vector<SimAdsb> adsb;   ///< sorted by time
  Bias true_bias;              ///< the systematic error drawn (kRigid or kPolar)
};


/// Runs a scenario on already-parsed trajectories (only points inside the time slice matter).
SimOutput simulate(const Scenario& scenario, const std::vector<Flight>& flights);

}  // namespace radreg
