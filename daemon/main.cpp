// radregd: registers radars against ADS-B and publishes corrected, filtered tracks over DDS.
#include <systemd/sd-daemon.h>

#include <csignal>
#include <cstring>
#include <iostream>

#include "io/json_reader.hpp"
#include "config.hpp"
#include "dds/node.hpp"
#include "log.hpp"
#include "preflight.hpp"
#include "service.hpp"

namespace {
void usage() {
  std::cerr << "usage: radregd --config FILE [--check-config]\n"
               "  --config FILE     the JSON configuration (see config/radregd.json)\n"
               "  --check-config    validate the configuration and exit\n";
}
}  // namespace

int main(int argc, char** argv) {
  std::string config_path;
  bool check_only = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--config") && i + 1 < argc) config_path = argv[++i];
    else if (!std::strcmp(argv[i], "--check-config")) check_only = true;
    else if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) { usage(); return 0; }
    else { usage(); return 2; }
  }
  if (config_path.empty()) { usage(); return 2; }
  // Block the signals in every thread (DDS threads inherit the mask); the main loop takes them
  // synchronously with sigtimedwait.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  try {
    radreg::DaemonConfig cfg = radreg::load_config(config_path);
    for (const auto& w : cfg.warnings) radreg::log::warn(w);
    // what the configuration points at: profiles, state directory, the watchdog (under systemd)
    std::uint64_t watchdog_usec = 0;
    if (sd_watchdog_enabled(0, &watchdog_usec) <= 0) watchdog_usec = 0;
    const std::vector<std::string> problems = radreg::preflight(cfg, watchdog_usec);
    for (const auto& p : problems) radreg::log::err(std::string("configuration error: ") + p);
    if (!problems.empty()) return 1;
    if (check_only) {
      std::cout << config_path << ": configuration is valid (" << cfg.restart.radars.size() << " radar(s))\n";
      return 0;
    }
    radreg::Service service(std::move(cfg));
    return service.run();
  } catch (const radreg::ConfigError& e) {
    radreg::log::err(std::string("configuration error: ") + e.what());
    return 1;
  } catch (const radreg::dds::DdsError& e) {
    radreg::log::err(std::string("DDS error: ") + e.what());
    return 1;
  } catch (const std::exception& e) {
    radreg::log::err(std::string("fatal: ") + e.what());
    return 1;
  }
}
