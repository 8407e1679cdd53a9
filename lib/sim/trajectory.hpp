// Real aircraft trajectories (the truth of a simulated scenario), parsed from the CSV format of
// shared/data/README.md. Parsing only: the caller reads (and gunzips) the file.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "types/samples.hpp"

namespace radreg {

struct TrajectoryPoint {
  Time time = 0.0;
  Geodetic position;            ///< WGS-84; height = the file's altitude taken as ellipsoidal height
  double baro_altitude_m = kNaN;  ///< the file's barometric altitude, metres
};

/// One flight: the rows of one (icao24, callsign) pair, split where the gap between two rows
/// exceeds `max_gap_s` (one pair can hold more than one flight). Points sorted by time.
struct Flight {
  Icao24 icao24 = 0;
  std::string callsign;
  std::vector<TrajectoryPoint> points;
};

struct TrajectoryParseStats {
  std::size_t rows = 0;          ///< data rows read
  std::size_t used = 0;          ///< rows inside the time slice with a full position
  std::size_t incomplete = 0;    ///< rows with a missing position or altitude (skipped)
  std::size_t malformed = 0;     ///< rows that could not be parsed (skipped)
};

/// Parses the CSV text, keeping rows with t0 <= time <= t1. Columns are found by header name
/// (time_unix_s, icao24, callsign, latitude_deg, longitude_deg, baro_altitude_ft; geo_altitude_ft
/// is not used: the scenario format takes the file's altitude in feet as the truth's height).
/// Flights are returned ordered by (icao24, callsign, first time). Throws std::runtime_error when
/// a required column is missing.
std::vector<Flight> parse_trajectory_csv(std::string_view csv, Time t0, Time t1,
                                         double max_gap_s = 120.0,
                                         TrajectoryParseStats* stats = nullptr);

}  // namespace radreg
