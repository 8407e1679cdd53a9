// The sections of radreg-bench, one file each (section_<name>.cpp).
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "bench_node.hpp"
#include "daemon_run.hpp"
#include "stats.hpp"

namespace radreg::bench {

/// The plot rates of the daemon-in-the-loop section; the bare round trip is also measured paced
/// at each rate below kBackToBackRate (an idle core between samples wakes up slower than a busy
/// one, on both sides of the loop), back to back above it.
inline const std::vector<double> kDaemonRates{500, 2000, 20000};
inline constexpr double kBackToBackRate = 5000;

struct DdsFigures {
  Quantiles q;                        ///< back to back
  std::map<double, Quantiles> paced;  ///< one ping per 1/rate s
  std::size_t timeouts = 0;
  /// The limit for a daemon run at `rate`.
  const Quantiles& at(double rate) const {
    const auto it = paced.find(rate);
    return it == paced.end() ? q : it->second;
  }
};

/// dds: bare DDS round trip, RadarPlot ping-pong with a child `radreg-bench --pong`.
std::optional<DdsFigures> section_dds(Env& env, Bench& b);
/// The --pong child: echoes every Ping as a Pong from the DDS listener thread.
int run_pong(const Options& o);
/// daemon: plot published -> its FilteredTrack received, at kDaemonRates.
void section_daemon(Env& env, Bench& b, const std::optional<DdsFigures>& dds_fig);
/// throughput: the highest paced rate radregd keeps with nothing lost and no growing latency.
void section_throughput(Env& env, Bench& b);
/// memory: peak RSS of radregd with 4000 tracks over 10 radars and a full sliding window.
void section_memory(Env& env, Bench& b);
/// lib: the bench_* Google Benchmark programs of the build directory.
void section_lib(Env& env);

}  // namespace radreg::bench
