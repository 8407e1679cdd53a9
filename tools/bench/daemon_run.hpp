// radreg-bench's radregd runs: a radregd on a temporary config, the paced stream of plots and
// ADS-B into it, and the latency figures of a phase.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench_node.hpp"
#include "child.hpp"
#include "options.hpp"
#include "stats.hpp"
#include "traffic.hpp"

namespace radreg::bench {

struct Env {
  Options opt;
  std::string radregd;
  std::filesystem::path tmp;
  int daemon_runs = 0;
};

/// A radregd on its own config (time reference "data", loopback profile, the bench's domain).
class Daemon {
 public:
  Daemon(Env& env, Bench& bench, const std::vector<Geodetic>& sites, const std::string& extra_bias = "");
  ~Daemon() { stop(); }
  pid_t pid() const { return child_->pid(); }
  bool running() { return child_->running(); }
  void stop();
  const std::string& log() const { return log_; }

 private:
  std::string instance_, log_;
  std::unique_ptr<Child> child_;
  Bench* bench_ = nullptr;
};

struct StreamResult {
  std::size_t seq_from = 0, seq_to = 0;
  std::uint64_t plots = 0, adsb = 0;
  double seconds = 0;
  double achieved = 0;  ///< plots per second actually written
};
/// Publishes plots [j0, j0+n) paced at `rate` plots/s (wall), with the ADS-B reports whose data
/// time falls before each plot; `m` is the next ADS-B index (continued across calls). The
/// traffic is simulated before the pacing starts.
StreamResult stream(Bench& b, Traffic& tr, std::uint64_t j0, std::uint64_t n, double rate, std::uint64_t& m);

/// Waits until every plot published so far has its FilteredTrack (or nothing arrives for 3 s).
void drain(Bench& b, std::chrono::seconds max = std::chrono::seconds(60));

struct LatencyFigures {
  Quantiles total, in;
  std::size_t lost = 0;
  double first_p50 = NAN, last_p50 = NAN;  ///< p50 of the first and last 10 % (by publish order)
};
LatencyFigures figures(Bench& b, const StreamResult& s);

/// One radar, 1000 tracks, ADS-B for every tenth: the traffic of the daemon and throughput sections.
TrafficConfig single_radar_traffic();

}  // namespace radreg::bench
