// A simulated scenario, as specified by shared/docs/scenarios.md (parsed from JSON by
// tools/common/scenario_file; lib/ never sees JSON). Units as in the key names.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "types/samples.hpp"

namespace radreg {

struct ScenarioRadar {
  SensorId id = 0;
  Geodetic site;                      ///< WGS-84 antenna position, ellipsoidal height
  double scan_period_s = 4.0;
  double max_range_m = 250000.0;
  double detection_probability = 1.0;
};

struct ScenarioTraffic {
  std::string source;                 ///< trajectory file, resolved by the loader
  Time start_unix_s = 0.0;
  double duration_s = 0.0;
  int max_tracks = 0;
  double adsb_period_s = 1.0;
  double non_cooperative_share = 0.0;
};

struct ScenarioAdsbError {
  double horizontal_sigma_m = 0.0;    ///< per horizontal axis (east and north), at the aircraft
  double vertical_sigma_m = 0.0;
};

/// The paper's error model, in the radar-centred ENU frame:
/// measured = R · true + offset + N(0, diag(noise²)), R one rotation about a random axis through
/// the site with its angle drawn uniformly from rotation_deg.
struct CartesianError {
  std::array<double, 3> offset_m{};
  std::array<double, 3> noise_sigma_m{};
  std::array<double, 2> rotation_deg{};
};

/// The radar's own error model (see PolarBias in types/bias.hpp for the signs).
struct PolarError {
  double range_offset_m = 0.0;
  double range_gain = 1.0;
  double azimuth_offset_deg = 0.0;
  double elevation_offset_deg = 0.0;
  double time_offset_s = 0.0;
  double range_sigma_m = 0.0;
  double azimuth_sigma_deg = 0.0;
  double elevation_sigma_deg = 0.0;
};

struct Scenario {
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  ScenarioRadar radar;
  ScenarioTraffic traffic;
  ScenarioAdsbError adsb_error;
  std::optional<CartesianError> cartesian;  ///< exactly one of cartesian and polar is set
  std::optional<PolarError> polar;
};

}  // namespace radreg
