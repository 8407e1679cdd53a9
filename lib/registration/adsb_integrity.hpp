// ADS-B integrity for the bias window: which flights' matched pairs may steer the bias.
//
// ADS-B is not always truth (a bad GNSS source, a late report, pressure altitude sent as
// geometric height, a degraded source, a spoofed or duplicated address). Two kinds of check,
// both per flight (ICAO address), both giving a reason:
//
//  1. On the reports themselves (AdsbReportMonitor, fed with every report in time order):
//     * NACp below `min_nacp` or NIC below `min_nic` (the aircraft says its position is poor);
//     * kinematics between a flight's consecutive reports: a position jump beyond what
//       `max_speed_mps` allows over the elapsed time (plus `jump_tolerance_m` of noise), a height
//       change beyond `max_climb_mps` (plus `climb_tolerance_m`), a report time going backwards;
//     * duplicate address: two positions for one address at once — a report inconsistent with the
//       flight's last position but consistent with the other position seen under that address
//       recently (the flight jumps back and forth between two places).
//     A flight flagged at any time within the bias window is excluded from it for that reason.
//
//  2. On the matched pairs against the radar (flight_consistency), with a reference bias (the
//     current one): each flight's residuals (corrected radar − ADS-B, in the radar's range /
//     azimuth / elevation, normalised by the measurement noise) have a mean and a spread. Under
//     "healthy", a flight's mean differs from the flights' median by its sampling error
//     (pooled within-flight sigma² / n) plus the between-flight scatter τ² (estimated robustly
//     from the flights themselves: MAD² of the means less the median sampling variance), and its
//     log spread differs from the flights' median log spread by its sampling error (1 / 2ν,
//     ν = 0.8 (n − 1) for the clipped sigma) plus their between-flight scatter, estimated the same
//     way (a cartesian radar noise seen in polar terms varies with range). A flight is excluded:
//     * "mean_residual" when Σ_axes z² > `mean_chi2` (3 degrees of freedom);
//     * "spread" when on some axis the z of its log spread exceeds `spread_z` and its sigma is
//       at least `spread_min_ratio` times the pooled one.
//     Flights with fewer than `min_pairs` pairs are not tested (not excluded on noise), nor is
//     any flight when fewer than `min_flights` are testable (no reference scatter).
//
// Pure computation: no clock, no I/O. The daemon's engine calls it in the bias worker.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "geo/frames.hpp"
#include "types/bias.hpp"
#include "registration/integrity_reason.hpp"
#include "types/pairs.hpp"
#include "types/samples.hpp"

namespace radreg {


struct AdsbIntegrityConfig {
  bool enabled = true;
  /// NACp 7 = EPU < 0.1 NM (185 m); NACp 6 allows 0.3 NM (556 m), which is the size of a radar's
  /// own error at 100 km and would bias more than it informs. 0 (unknown) is accepted when
  /// `accept_unknown_quality` (feeds without quality items).
  int min_nacp = 7;
  /// NIC 5 = containment radius < 1 NM: below it the source itself doubts its integrity.
  int min_nic = 5;
  bool accept_unknown_quality = true;
  double max_speed_mps = 400.0;     ///< ground speed no airliner exceeds (Mach 1.2 at altitude)
  double jump_tolerance_m = 300.0;  ///< noise allowed on top of max_speed × elapsed time
  double max_climb_mps = 60.0;      ///< 12 000 ft/min
  double climb_tolerance_m = 150.0;
  double duplicate_window_s = 30.0; ///< how long the other position of a jump is remembered
  // the consistency test against the radar
  std::size_t min_pairs = 20;
  std::size_t min_flights = 5;
  double mean_chi2 = 30.0;          ///< 3 dof: p ≈ 1.4e-6 per flight and run
  double spread_z = 5.0;
  double spread_min_ratio = 1.5;
  bool operator==(const AdsbIntegrityConfig&) const = default;
};

/// The noise the residuals are normalised by (the learnt measurement noise).
struct ResidualScale {
  double range_m = 30.0;
  double azimuth_deg = 0.06;
  double elevation_deg = 0.12;
};

/// Report-level checks, per address, fed in time order (worker thread).
class AdsbReportMonitor {
 public:
  explicit AdsbReportMonitor(const AdsbIntegrityConfig& cfg = {}) : cfg_(cfg) {}
  /// Checks one report; returns the first reason it is flagged for (kNone: fine).
  IntegrityReason add(const AdsbReport& r);
  /// The reason `icao` is flagged for at some time >= `since` (kNone: not flagged).
  IntegrityReason flagged_since(Icao24 icao, Time since) const;
  /// Forgets flights not heard of since `before`.
  void prune(Time before);
  std::size_t flights() const { return flights_.size(); }
  const AdsbIntegrityConfig& config() const { return cfg_; }

 private:
  struct Point {
    Time time = 0.0;
    Vec3 ecef = Vec3::Zero();
    double height_m = 0.0;
    bool valid = false;
  };
  struct FlightState {
    Point last, other;  // the flight's last position; the other position of a recent jump
    std::array<Time, kIntegrityReasons> flagged_at{};  // newest data time flagged per reason (0: never)
    Time heard = 0.0;
  };
  bool consistent(const Point& from, const Point& to) const;
  AdsbIntegrityConfig cfg_;
  std::unordered_map<Icao24, FlightState> flights_;
};

/// One flight's verdict from the consistency test.
struct FlightConsistency {
  Icao24 icao24 = 0;
  std::size_t pairs = 0;
  bool tested = false;
  std::array<double, 3> mean{};    ///< normalised mean residual (range, azimuth, elevation)
  std::array<double, 3> sigma{};   ///< normalised clipped sigma
  double mean_stat = 0.0;          ///< Σ z²
  double spread_stat = 0.0;        ///< the largest z of log sigma over the axes
  double spread_ratio = 0.0;       ///< sigma / pooled sigma on that axis
  IntegrityReason reason = IntegrityReason::kNone;
};

struct ConsistencyReport {
  std::vector<FlightConsistency> flights;  ///< every flight of the pairs, by address
  std::array<double, 3> pooled_sigma{};    ///< normalised within-flight sigma (median over flights)
  std::array<double, 3> between_sigma{};   ///< τ, normalised
  std::size_t tested = 0;
};

/// The consistency test of every flight of `pairs` against the radar corrected by `bias`.
ConsistencyReport flight_consistency(std::span<const MatchedPair> pairs, const Bias& bias, const ResidualScale& scale,
                                     const AdsbIntegrityConfig& cfg);

/// A flight left out of the bias window, and why.
struct FlightExclusion {
  Icao24 icao24 = 0;
  IntegrityReason reason = IntegrityReason::kNone;
  std::size_t pairs = 0;
};

}  // namespace radreg
