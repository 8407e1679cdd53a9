// Checks of what a valid configuration points at, before radregd starts (and all of them with
// --check-config): the Fast DDS profiles file and participant profile, the state directory, the
// systemd watchdog against the status period. Each problem is one message naming the key.
#pragma once

#include <string>
#include <vector>

#include "config.hpp"

namespace radreg {

/// The problems found (empty: ready to start). watchdog_usec: systemd's WatchdogSec in µs (0:
/// no watchdog), e.g. from sd_watchdog_enabled.
std::vector<std::string> preflight(const DaemonConfig& cfg, unsigned long long watchdog_usec);

}  // namespace radreg
