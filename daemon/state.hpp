// Persistence of each radar's current bias in the state directory: written atomically (temp
// file, fsync, rename, fsync of the directory) after every accepted estimate and at shutdown,
// restored at start. A corrupt file, an unknown version, or an entry whose radar site does not
// match the configuration is reported and ignored, never trusted.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "config.hpp"
#include "engine.hpp"

namespace radreg {

struct SavedBias {
  BiasEstimate estimate;
  MeasurementNoise noise;
  Geodetic site;  ///< the site the estimate belongs to (checked against the config)
};

/// Writes all entries to `dir`/bias-state.json atomically. Throws std::runtime_error.
void save_state(const std::string& dir, const std::map<SensorId, SavedBias>& entries);

struct LoadedState {
  std::map<SensorId, SavedBias> entries;  ///< the entries that passed every check
  std::vector<std::string> problems;      ///< why the file or some entries were ignored
  bool file_found = false;
};

/// Reads `dir`/bias-state.json and checks it against the configured radars.
LoadedState load_state(const std::string& dir, const std::vector<RadarConfig>& radars);

std::string state_file(const std::string& dir);

}  // namespace radreg
