// The scenario simulator (shared/docs/scenarios.md): from real trajectories and a scenario, the
// radar plots and ADS-B reports a deployed radreg would receive, plus the truth for scoring.
// Deterministic: the same scenario, seed and trajectories give the same samples, bit for bit.
// Every random draw comes from an Rng(seed, purpose) stream of its own (types/random.hpp), so a
// key that is absent draws nothing and disturbs no other draw: scenarios written before the
// "Field conditions" keys give the samples they always gave. The streams of radar index k are
// the purpose names below for k = 0 and "<name>/radar<k>" for k > 0.
//
// Choices the format leaves open (documented here, and in tools/README.md):
//   * The truth is the trajectory file's points in the first radar's ENU frame, per axis a natural
//     cubic spline (only points inside the scenario's time slice are used): interpolating at
//     traffic.truth_tolerance_m = 0, else Reinsch's smoothing spline with one weight for the three
//     axes and an RMS 3-D residual equal to the tolerance — or the least-squares line per axis if
//     that is already within it (sim/truth_path.hpp, sync/smoothing_spline.hpp).
//   * The antenna points north at traffic.start_unix_s and turns clockwise at 360°/scan_period.
//     A target is seen when the beam passes its (true) azimuth, solved by fixed-point iteration.
//   * Coverage: slant range <= max_range_m and true elevation >= 0 (line of sight above the
//     horizon; refraction does not extend it). "Time in coverage" for max_tracks is the total
//     length of trajectory intervals whose two ends are both covered by at least one radar (the
//     union of the radars' coverage); ties are broken by (icao24, callsign, start time).
//   * Track numbers ("track-numbers"): 1000 + a seeded permutation of 0..N-1 per radar.
//     "unstable" ("track-number-changes"): for each flight in order, change times t_begin + E1,
//     + E2, ... over its span (E ~ exponential, mean track_number_lifetime_s), whether or not the
//     radar sees it then; the fresh numbers are 1000 + N, 1000 + N + 1, ... in time order of the
//     changes across flights, never reused (on ASTERIX, I161 keeps the low 12 bits).
//   * Plots: detection ("detection"), then noise ("radar-noise"); the Cartesian rotation
//     ("rotation"). Polar model: refraction (if any) bends the true elevation, then the bias at the
//     plot's TRUE time (TrueBias::at) is applied, then Gaussian noise. Cartesian model: the
//     refracted elevation (if any) moves the true position, then R · p + offset + noise.
//     A 2-D radar (elevation "none") draws the same noise and reports elevation 0, flagged
//     ElevationSource::kNone. Mode S: cooperative flights' plots carry their icao24. Mode C: every
//     real flight's plots (cooperative or not) carry round((h − offset) / 25 ft) × 25 ft, h the
//     truth's height above the ellipsoid at the true time (the format's "true height").
//   * False alarms ("false-alarms"): per scan k (from start, while the beam time is within the
//     slice) a Poisson count; each one uniform in slant range (0, max_range_m], azimuth [0, 360),
//     elevation [0, max] (0 on a 2-D radar), reported at the beam's time at its azimuth,
//     t0 + (k + az/360)·T, exactly as drawn (no bias, no noise: clutter is not a target).
//   * Non-cooperative flights: round(share × N) of the selected flights, drawn from the seed
//     ("non-cooperative"), the same for every radar.
//   * ADS-B ("adsb-noise"): N(0, horizontal_sigma²) on east and north at the aircraft,
//     N(0, vertical²) on height. Reports every adsb_period_s on the grid start + k·period (true
//     time), over the flight's span inside the slice (ADS-B ground stations are not limited to the
//     radars' coverage). NACp adsb_error.nacp, NIC 8; baro height = the truth's height.
//   * ADS-B faults ("adsb-faults"): the cooperative flights are shuffled once and the faults take
//     consecutive blocks in file order, so no flight is in two faults (a ghost's source too).
//     position_offset adds offset_m [e, n, u] in the aircraft's local frame to the noise;
//     time_offset keeps the true times on the grid and stamps them true + offset_s;
//     baro_as_geometric sets both the geometric height and the baro field to true height −
//     offset_m (noise free, the pressure altitude); degraded uses its horizontal sigma and NACp.
//     Ghosts (addresses: "ghost-addresses"; noise: "ghost-adsb-noise") are flights appended after
//     the real ones: the source's points shifted by shift_m [e, n, u] in each point's local frame,
//     with the source's callsign, a fresh 24-bit address never seen in the slice, a truth path
//     of their own, no radar plots, and ADS-B like any cooperative flight. More faulty flights
//     than cooperative flights is a ScenarioError naming the fault.
//   * Several radars: one truth (in the first radar's frame, converted to each radar's frame),
//     one set of flights and of non-cooperative ones, one ADS-B picture; each radar its own track
//     numbers, detections, noise, rotation and false alarms (streams by index, above).
//   * radar.nominal_accuracy is carried in SimRadar::radar for the evaluator; the simulator does
//     not use it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "geo/frames.hpp"
#include "sim/scenario.hpp"
#include "sim/trajectory.hpp"
#include "sim/true_bias.hpp"
#include "sim/truth_path.hpp"
#include "types/bias.hpp"

namespace radreg {

/// One true aircraft (or a ghost that exists only in ADS-B).
struct SimFlight {
  Icao24 icao24 = 0;
  std::string callsign;
  bool cooperative = true;         ///< sends ADS-B (false: the radars still see it)
  bool ghost = false;              ///< exists only in ADS-B (no radar echo)
  std::size_t ghost_of = SIZE_MAX; ///< ghosts: index of the copied flight
  AdsbFaultKind fault = AdsbFaultKind::kNone;  ///< the ADS-B fault of its reports (kGhost for ghosts)
  std::size_t fault_index = SIZE_MAX;          ///< index into Scenario::adsb_faults (SIZE_MAX: none)
  double time_in_coverage_s = 0.0; ///< in the coverage of any radar
};

/// One plot of one radar, with its truth.
struct SimPlot {
  RadarPlot plot;                  ///< what goes on DDS (track number per the radar's rule)
  bool false_alarm = false;        ///< clutter: no flight
  std::size_t flight = SIZE_MAX;   ///< index into SimOutput::flights (SIZE_MAX for false alarms)
  Time true_time = 0.0;            ///< when the beam actually passed the target
  Vec3 true_enu = Vec3::Zero();    ///< noiseless position at true_time, this radar's ENU, m
  Polar true_polar;                ///< noiseless geometry at true_time (straight line, no refraction)
};

struct SimAdsb {
  AdsbReport report;
  std::size_t flight = 0;          ///< index into SimOutput::flights
};

/// One radar of the scenario.
struct SimRadar {
  ScenarioRadar radar;             ///< its settings (id, site, ..., errors, nominal accuracy)
  std::vector<SimPlot> plots;      ///< sorted by reported time
  TrueBias bias;                   ///< the systematic error as a function of time (rigid: constant)
};

struct SimOutput {
  std::vector<SimFlight> flights;  ///< the selected flights, then the ghosts
  std::vector<TruthPath> paths;    ///< truth of flights[i] (ghosts: their own shifted path)
  std::vector<SimRadar> radars;    ///< one per radar, in the scenario's order
  std::vector<SimAdsb> adsb;       ///< shared by every radar, sorted by time
};

/// Runs a scenario on already-parsed trajectories (only points inside the time slice matter).
/// Throws ScenarioError for a scenario it cannot play (the message names the key).
SimOutput simulate(const Scenario& scenario, const std::vector<Flight>& flights);

}  // namespace radreg
