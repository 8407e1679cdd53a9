// A DDS peer for integration tests: publishes plots/ADS-B and keeps what radregd publishes.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "dds/adapter.hpp"
#include "dds/node.hpp"
#include "radregPubSubTypes.h"

namespace radreg::test {

class Probe {
 public:
  Probe(int domain, const std::string& profiles) {
    radreg::dds::NodeOptions o;
    o.domain_id = domain;
    o.profiles_file = profiles;
    o.name = "probe";
    node_ = std::make_unique<radreg::dds::Node>(o);
    using radreg::dds::fdds::TypeSupport;
    auto* tp = node_->topic(radreg::dds::kTopicRadarPlot, TypeSupport(new msg::RadarPlotPubSubType()));
    auto* ta = node_->topic(radreg::dds::kTopicAdsbReport, TypeSupport(new msg::AdsbReportPubSubType()));
    auto* tt = node_->topic(radreg::dds::kTopicFilteredTrack, TypeSupport(new msg::FilteredTrackPubSubType()));
    auto* tb = node_->topic(radreg::dds::kTopicBiasEstimate, TypeSupport(new msg::BiasEstimatePubSubType()));
    auto* ts = node_->topic(radreg::dds::kTopicDaemonStatus, TypeSupport(new msg::DaemonStatusPubSubType()));
    plots_ = node_->writer(tp, radreg::dds::Stream::kSamples, 5000);
    adsb_ = node_->writer(ta, radreg::dds::Stream::kSamples, 5000);
    node_->reader(tt, radreg::dds::Stream::kSamples, &lt_, 2000);
    node_->reader(tb, radreg::dds::Stream::kState, &lb_);
    node_->reader(ts, radreg::dds::Stream::kState, &ls_);
  }
  ~Probe() { node_.reset(); }

  bool wait_daemon(std::chrono::milliseconds t) {
    return radreg::dds::Node::wait_matched(plots_, 1, t) && radreg::dds::Node::wait_matched(adsb_, 1, t);
  }
  void publish(const RadarPlot& p) {
    msg::RadarPlot m = radreg::dds::to_msg(p);
    plots_->write(&m);
  }
  void publish(const AdsbReport& a) {
    msg::AdsbReport m = radreg::dds::to_msg(a);
    adsb_->write(&m);
  }

  void clear() {
    std::lock_guard lk(mu_);
    tracks_.clear();
    biases_.clear();
    has_status_ = false;
  }
  std::vector<FilteredTrack> tracks() {
    std::lock_guard lk(mu_);
    return tracks_;
  }
  std::vector<BiasEstimate> biases() {
    std::lock_guard lk(mu_);
    return biases_;
  }
  bool has_status() {
    std::lock_guard lk(mu_);
    return has_status_;
  }
  msg::DaemonStatus status() {
    std::lock_guard lk(mu_);
    return status_;
  }
  std::uint64_t counter(const std::string& name) {
    std::lock_guard lk(mu_);
    for (const auto& c : status_.counters())
      if (c.name().to_string() == name) return c.value();
    return ~0ULL;
  }
  /// Polls `pred` until true or the timeout passes.
  static bool eventually(const std::function<bool()>& pred, std::chrono::milliseconds t) {
    const auto end = std::chrono::steady_clock::now() + t;
    while (std::chrono::steady_clock::now() < end) {
      if (pred()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return pred();
  }

 private:
  template <class Msg, class Fn>
  struct L : radreg::dds::fdds::DataReaderListener {
    explicit L(Fn f) : fn(std::move(f)) {}
    void on_data_available(radreg::dds::fdds::DataReader* r) override {
      radreg::dds::fdds::SampleInfo info;
      Msg m;
      while (r->take_next_sample(&m, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
        if (info.valid_data) fn(m);
    }
    Fn fn;
  };
  using TrackFn = std::function<void(const msg::FilteredTrack&)>;
  using BiasFn = std::function<void(const msg::BiasEstimate&)>;
  using StatusFn = std::function<void(const msg::DaemonStatus&)>;

  std::mutex mu_;
  std::vector<FilteredTrack> tracks_;
  std::vector<BiasEstimate> biases_;
  msg::DaemonStatus status_;
  bool has_status_ = false;
  L<msg::FilteredTrack, TrackFn> lt_{[this](const msg::FilteredTrack& m) {
    std::lock_guard lk(mu_);
    tracks_.push_back(radreg::dds::from_msg(m));
  }};
  L<msg::BiasEstimate, BiasFn> lb_{[this](const msg::BiasEstimate& m) {
    std::lock_guard lk(mu_);
    biases_.push_back(radreg::dds::from_msg(m));
  }};
  L<msg::DaemonStatus, StatusFn> ls_{[this](const msg::DaemonStatus& m) {
    std::lock_guard lk(mu_);
    status_ = m;
    has_status_ = true;
  }};
  std::unique_ptr<radreg::dds::Node> node_;
  radreg::dds::fdds::DataWriter* plots_ = nullptr;
  radreg::dds::fdds::DataWriter* adsb_ = nullptr;
};

}  // namespace radreg::test
