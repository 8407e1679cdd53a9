// Recordings of radregd's output topics: JSON lines, one sample per line, written by
// radreg-record and read by radreg-eval --tracks. Line shapes:
//   {"topic":"FilteredTrack","sensor":1,"track":1003,"t":..,"enu_m":[e,n,u],"vel_enu_mps":[..],
//    "lat_deg":..,"lon_deg":..,"height_m":..,"range_m":..,"azimuth_deg":..,"elevation_deg":..,
//    "associated":true,"icao24":1234,"bias_version":2,"cov_diag":[6 numbers]}
//   {"topic":"BiasEstimate","sensor":1,"version":2,"computed":..,"method":"..","model":1,
//    "rotation_colmajor":[9],"translation_m":[3],"rigid_cov_colmajor":[36],"rigid_sqrt_crlb":[6],
//    "polar":[5],"polar_sigma":[5],"polar_sqrt_crlb":[5],"polar_held":[5],
//    "tracks_used":..,"points_used":..,"residual_before_m":..,"residual_after_m":..}
//   {"topic":"DaemonStatus", ...the status fields...}
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "types/bias.hpp"
#include "types/track.hpp"

namespace radreg {

nlohmann::json to_json(const FilteredTrack& t);
nlohmann::json to_json(const BiasEstimate& b);
FilteredTrack track_from_json(const nlohmann::json& j);
BiasEstimate bias_from_json(const nlohmann::json& j);

struct Recording {
  std::vector<FilteredTrack> tracks;
  std::vector<BiasEstimate> biases;   ///< in arrival order
  std::size_t status_lines = 0;
  std::size_t bad_lines = 0;
};

/// Reads a recording; throws std::runtime_error if the file cannot be read.
Recording read_recording(const std::string& path);

}  // namespace radreg
