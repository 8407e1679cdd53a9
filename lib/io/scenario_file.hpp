// Loading a scenario (shared/docs/scenarios.md) and its trajectories from files.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/simulator.hpp"
#include "sim/trajectory.hpp"

namespace radreg {

/// Parses a scenario file strictly (unknown keys and out-of-range values are errors naming the
/// key). traffic.source is resolved relative to the scenario file. Throws ConfigError.
Scenario load_scenario(const std::string& path);

/// Reads a whole file, gunzipping it when it is gzip-compressed. Throws std::runtime_error.
std::string read_maybe_gzip(const std::string& path);

/// Loads the scenario's trajectories (only the scenario's time slice) and runs the simulator.
SimOutput simulate_file(const Scenario& scenario);

}  // namespace radreg
