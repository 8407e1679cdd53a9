#include "preflight.hpp"

#include <unistd.h>

#include <filesystem>

#include "dds/node.hpp"

namespace radreg {

std::vector<std::string> preflight(const DaemonConfig& cfg, unsigned long long watchdog_usec) {
  std::vector<std::string> out;
  const std::string& file = cfg.source_file;
  const RestartSettings& rs = cfg.restart;
  if (!rs.dds.profiles_file.empty()) {
    if (const std::string e = dds::check_profiles(rs.dds.profiles_file, rs.dds.participant_profile); !e.empty())
      out.push_back(file + ": key 'dds.profiles_file': " + e);
  }
  if (!rs.state_dir.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_directory(rs.state_dir, ec))
      out.push_back(file + ": key 'state_dir': '" + rs.state_dir + "' is not a directory");
    else if (::access(rs.state_dir.c_str(), W_OK | X_OK) != 0)
      out.push_back(file + ": key 'state_dir': '" + rs.state_dir + "' is not writable by this user");
  }
  if (watchdog_usec > 0) {
    // the watchdog is fed once per status period: two periods must fit in WatchdogSec
    const double watchdog_s = static_cast<double>(watchdog_usec) * 1e-6;
    if (2.0 * cfg.live.status_period_s > watchdog_s)
      out.push_back(file + ": key 'status_period_s': " + std::to_string(cfg.live.status_period_s) +
                    " s is more than half the systemd watchdog (WatchdogSec " + std::to_string(watchdog_s) +
                    " s): the watchdog would kill radregd");
  }
  return out;
}

}  // namespace radreg
