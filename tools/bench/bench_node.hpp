// The one DDS participant of radreg-bench: publishes plots and ADS-B like radreg-sim, takes
// radregd's FilteredTrack (to the track matcher), DaemonStatus and BiasEstimate, and runs the
// bare ping-pong. Every reader reads through dds/reader.hpp's SampleListener. The loopback
// profile's unicast discovery does not reliably discover peers from a second participant created
// later in the same process, hence one for every section.
#pragma once

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "counters.hpp"
#include "dds/node.hpp"
#include "matcher.hpp"
#include "radreg.h"
#include "types/bias.hpp"

namespace radreg::bench {

namespace fdds = radreg::dds::fdds;

inline constexpr const char* kTopicPing = "radreg/bench/Ping";
inline constexpr const char* kTopicPong = "radreg/bench/Pong";

class Bench {
 public:
  Bench(int domain, const std::string& profiles, const std::string& participant_profile);
  ~Bench();

  Matcher matcher;

  // --- radregd
  /// The instance name of the radregd whose status counts from now on.
  void expect_instance(const std::string& name);
  /// Waits until radregd `instance_` is matched on every topic and has published a status.
  bool wait_daemon(std::chrono::milliseconds t);
  /// Waits until no radregd is matched any more (after one stopped).
  void wait_no_daemon(std::chrono::milliseconds t);
  std::optional<msg::DaemonStatus> status();
  /// The counter in the latest status (0 before one).
  std::uint64_t counter(Counter c);
  /// Waits until the status shows counter c >= v (or the timeout passes).
  bool wait_counter(Counter c, std::uint64_t v, std::chrono::milliseconds t);
  /// The daemon's own hot-path latency (p50, p99, max per status period) since the last call.
  std::vector<std::array<double, 3>> take_daemon_latency();
  /// The latest BiasEstimate per radar; `count`: how many arrived in all.
  std::map<SensorId, BiasEstimate> biases(std::size_t* count = nullptr);

  // --- publishing
  void publish(const RadarPlot& p);
  void publish(const AdsbReport& a);

  // --- ping-pong
  bool wait_pong_peer(std::chrono::milliseconds t);
  /// One round trip; microseconds, or NaN after a 1-s timeout.
  double ping(std::uint32_t seq, const msg::RadarPlot& proto);

 private:
  void on_status(const msg::DaemonStatus& m);
  void on_bias(const msg::BiasEstimate& m);
  void on_pong(const msg::RadarPlot& m);

  std::unique_ptr<radreg::dds::Node> node_;
  fdds::Subscriber* sub_ = nullptr;
  fdds::DataWriter* w_plot_ = nullptr;
  fdds::DataWriter* w_adsb_ = nullptr;
  fdds::DataWriter* w_ping_ = nullptr;
  fdds::DataReader* r_track_ = nullptr;
  fdds::DataReader* r_pong_ = nullptr;
  std::unique_ptr<fdds::DataReaderListener> l_track_, l_status_, l_bias_, l_pong_;

  std::mutex mu_;
  std::string instance_;
  std::optional<msg::DaemonStatus> status_;
  std::vector<std::array<double, 3>> statuses_;
  std::map<SensorId, BiasEstimate> biases_;
  std::size_t bias_count_ = 0;

  std::mutex pong_mu_;
  std::condition_variable pong_cv_;
  std::uint32_t pong_seq_ = ~0u;
  std::int64_t pong_ns_ = 0;
};

}  // namespace radreg::bench
