// radreg-bench's track matcher: each plot published is matched to the FilteredTrack radregd
// publishes for it (same track number, nearest time within 1 s), for the latency of the plot.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

#include "radreg.h"
#include "traffic.hpp"

namespace radreg::bench {

class Matcher {
 public:
  static constexpr std::size_t kRing = 64;  ///< plots remembered per slot
  void reset(const Traffic* traffic);
  /// Before the write: registers the plot (its index in the vectors of latencies()).
  std::size_t sent(const RadarPlot& p);
  /// Stops matching (the traffic generator goes away); late samples are ignored.
  void detach();
  void received(const msg::FilteredTrack& m, std::int64_t recv_ns);
  std::size_t matched();
  std::size_t unmatched();
  /// Latencies (us, NaN = not received) of plots [from, to): total, and the publish -> radregd leg.
  void latencies(std::size_t from, std::size_t to, std::vector<float>& total, std::vector<float>& in);
  std::size_t size();

 private:
  struct Sent {
    TrackNumber tn = 0;
    double time = 0;
    std::int64_t send_ns = 0;
    double send_wall = 0;
    std::size_t seq = 0;
    bool matched = true;  // empty entries never match
  };
  std::mutex mu_;
  const Traffic* traffic_ = nullptr;
  std::vector<std::array<Sent, kRing>> rings_;
  std::vector<std::size_t> heads_;
  std::vector<float> lat_us_, in_us_;
  std::size_t matched_ = 0, unmatched_ = 0;
};

}  // namespace radreg::bench
