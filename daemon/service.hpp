// radregd: the DDS service around the per-radar engines.
//   DDS listener threads -> validate -> RadarEngine::on_plot -> FilteredTrack written (hot path:
//                           no queue and no thread hand-off between the plot and its track; no
//                           lock shared with the worker, no allocation in steady state)
//   bias worker thread   -> RadarEngine::associate every wake-up (cost follows the input rate),
//                           RadarEngine::recompute_bias on its schedule -> BiasEstimate written;
//                           it runs at a lower CPU priority (nice + kWorkerNice) than the hot path
//   main thread          -> signals, periodic DaemonStatus, sd_notify
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "config.hpp"
#include "data_clock.hpp"
#include "counters.hpp"
#include "dds/node.hpp"
#include "engine.hpp"
#include "latency.hpp"
#include "log.hpp"
#include "state.hpp"
#include "radreg.h"
#include "validate.hpp"

namespace radreg {

class Service {
 public:
  explicit Service(DaemonConfig cfg);
  ~Service();
  /// Runs until SIGINT/SIGTERM. Returns the process exit code.
  int run();

  // called from DDS listeners
  void on_plot(const msg::RadarPlot& m, double received_unix_s, std::chrono::steady_clock::time_point t0);
  void on_adsb(const msg::AdsbReport& m);

 private:
  struct Radar {
    std::unique_ptr<RadarEngine> engine;
    std::mutex hot_mu;  ///< serialises on_plot per radar (DDS may call from several threads)
  };
  TimeWindow time_window(const LiveSettings& l) const;
  void note_time(std::uint64_t source, double t);
  void worker_loop();
  void publish_status();
  void end_track(SensorId sensor, TrackNumber number);
  void reject(Counter c, Reject r, const std::string& detail);
  void restore_state();
  void save_state_now();
  void reload_config();
  bool healthy() const;

  DaemonConfig cfg_;
  std::map<SensorId, std::unique_ptr<Radar>> radars_;
  std::unique_ptr<dds::Node> node_;
  dds::fdds::DataWriter* w_track_ = nullptr;
  dds::fdds::DataWriter* w_bias_ = nullptr;
  dds::fdds::DataWriter* w_status_ = nullptr;
  std::unique_ptr<dds::fdds::DataReaderListener> l_plot_, l_adsb_;

  Counters counters_;
  DataClock data_clock_;  // the data clock: the median over sources (data_clock.hpp)
  LatencyHistogram latency_;
  log::RateLimited bad_input_log_{5, std::chrono::seconds(60)};

  std::atomic<std::int64_t> worker_heartbeat_ns_{0};
  std::mutex state_mu_;
  std::atomic<std::shared_ptr<const LiveSettings>> live_;
  std::atomic<bool> stop_{false};
  std::mutex worker_mu_;
  std::condition_variable worker_cv_;
  std::thread worker_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace radreg
