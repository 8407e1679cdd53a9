// A simulated scenario, as specified by shared/docs/scenarios.md (parsed from JSON by
// lib/io/scenario_file; the pure areas of lib/ never see JSON). Units as in the key names. Every
// default below is the format's default, which reproduces the scenarios written before the
// "Field conditions" keys existed, bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/true_bias.hpp"
#include "types/samples.hpp"

namespace radreg {

/// A scenario the simulator cannot play (found only once the traffic is known, e.g. more faulty
/// ADS-B flights than cooperative flights). The message starts with the key: "adsb_faults[2].flights: ...".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The paper's error model, in the radar-centred ENU frame:
/// measured = R · true + offset + N(0, diag(noise²)), R one rotation about a random axis through
/// the site with its angle drawn uniformly from rotation_deg.
struct CartesianError {
  std::array<double, 3> offset_m{};
  std::array<double, 3> noise_sigma_m{};
  std::array<double, 2> rotation_deg{};
};

/// The radar's own error model (see PolarBias in types/bias.hpp for the signs), with its bias
/// changing in time (true_bias.hpp: drift from the start, steps at given times).
struct PolarError {
  double range_offset_m = 0.0;
  double range_gain = 1.0;
  double azimuth_offset_deg = 0.0;
  double elevation_offset_deg = 0.0;
  double time_offset_s = 0.0;
  double range_sigma_m = 0.0;
  double azimuth_sigma_deg = 0.0;
  double elevation_sigma_deg = 0.0;
  PolarDrift drift_per_hour;        ///< radar_error.polar.drift_per_hour (default: none)
  std::vector<PolarStep> steps;     ///< radar_error.polar.steps, at_s strictly increasing
};

/// radar.track_numbers: what the plots carry as radar track number.
enum class TrackNumbering : std::uint8_t {
  kRadar = 0,     ///< each flight keeps one number (1000 + a seeded permutation)
  kNone = 1,      ///< no track number (a plot extractor's output)
  kUnstable = 2,  ///< a flight's number changes to a fresh one after Exp(track_number_lifetime_s)
};

/// radar.elevation.
enum class ElevationMeasurement : std::uint8_t {
  kMeasured = 0,  ///< a 3-D radar
  kNone = 1,      ///< a 2-D radar: plots carry no elevation (ElevationSource::kNone, field 0)
};

/// radar.refraction.
enum class Refraction : std::uint8_t {
  kNone = 0,              ///< straight-line geometry
  kFourThirdsEarth = 1,   ///< effective earth k = 4/3 (geo/refraction.hpp)
};

/// radar.nominal_accuracy: what the operator's configuration states (1σ). Not used by the
/// simulator; the evaluator gives it to the methods as their prior. It may be wrong.
struct NominalAccuracy {
  double range_sigma_m = 0.0;
  double azimuth_sigma_deg = 0.0;
  double elevation_sigma_deg = 0.0;
};

/// One radar of the scenario: every radar.* key and its own radar_error.
struct ScenarioRadar {
  SensorId id = 0;
  Geodetic site;                      ///< WGS-84 antenna position, ellipsoidal height
  double scan_period_s = 4.0;
  double max_range_m = 250000.0;
  double detection_probability = 1.0;
  TrackNumbering track_numbers = TrackNumbering::kRadar;
  double track_number_lifetime_s = 0.0;     ///< mean, s; set (> 0) only with kUnstable
  double false_alarms_per_scan = 0.0;       ///< Poisson mean per scan
  double false_alarm_max_elevation_deg = 10.0;
  bool mode_s = false;                      ///< plots of cooperative flights carry the address
  bool mode_c = false;                      ///< plots carry Mode C (pressure altitude)
  double pressure_altitude_offset_m = 0.0;  ///< Mode C = true height − this, rounded to 25 ft
  ElevationMeasurement elevation = ElevationMeasurement::kMeasured;
  Refraction refraction = Refraction::kNone;
  std::optional<NominalAccuracy> nominal_accuracy;  ///< absent: the implementation's default
  std::optional<CartesianError> cartesian;  ///< exactly one of cartesian and polar is set
  std::optional<PolarError> polar;
};

struct ScenarioTraffic {
  std::string source;                 ///< trajectory file, resolved by the loader
  Time start_unix_s = 0.0;
  double duration_s = 0.0;
  int max_tracks = 0;
  double adsb_period_s = 1.0;
  double non_cooperative_share = 0.0;
  /// RMS 3-D distance (m) allowed between each flight's truth and its source points: 0 = the
  /// interpolating spline; > 0 = Reinsch's smoothing spline (sync/smoothing_spline.hpp).
  double truth_tolerance_m = 0.0;
};

struct ScenarioAdsbError {
  double horizontal_sigma_m = 0.0;    ///< per horizontal axis (east and north), at the aircraft
  double vertical_sigma_m = 0.0;
  int nacp = 9;                       ///< the NACp every report carries (0..11)
};

/// adsb_faults[].type.
enum class AdsbFaultKind : std::uint8_t {
  kNone = 0,
  kPositionOffset = 1,   ///< reports displaced by offset_m [e, n, u] in the aircraft's local frame
  kTimeOffset = 2,       ///< reported time − true time = offset_s
  kBaroAsGeometric = 3,  ///< geometric height field = pressure altitude = true height − baro_offset_m
  kDegraded = 4,         ///< horizontal noise horizontal_sigma_m, NACp nacp
  kGhost = 5,            ///< an extra flight in ADS-B only: a copy shifted by shift_m, fresh address
};

/// One entry of adsb_faults: `flights` distinct cooperative flights (never one flight in two
/// faults), drawn from the seed. Only the fields of its kind are meaningful.
struct AdsbFault {
  AdsbFaultKind kind = AdsbFaultKind::kNone;
  int flights = 0;
  std::array<double, 3> offset_m{};   ///< kPositionOffset: east, north, up, m
  double offset_s = 0.0;              ///< kTimeOffset: s
  double baro_offset_m = 0.0;         ///< kBaroAsGeometric: m (the key is "offset_m")
  int nacp = 0;                       ///< kDegraded
  double horizontal_sigma_m = 0.0;    ///< kDegraded, per horizontal axis, m
  std::array<double, 3> shift_m{};    ///< kGhost: east, north, up, m
};

struct Scenario {
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  /// The radars in the file's order: one for "radar" + "radar_error", or the "radars" array.
  std::vector<ScenarioRadar> radars;
  ScenarioTraffic traffic;
  ScenarioAdsbError adsb_error;
  std::vector<AdsbFault> adsb_faults;
};

/// The name of a fault kind as in the file ("position_offset", ...; "none").
const char* to_string(AdsbFaultKind kind);

}  // namespace radreg
