// A DDS peer for integration tests: publishes plots/ADS-B and keeps what radregd publishes; with
// `listen_inputs`, it also keeps the RadarPlot and AdsbReport samples others publish (e.g. the
// ASTERIX bridge).
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "counters.hpp"
#include "dds/adapter.hpp"
#include "dds/node.hpp"
#include "dds/reader.hpp"
#include "dds/status.hpp"
#include "radregPubSubTypes.h"

namespace radreg::test {

class Probe {
 public:
  Probe(int domain, const std::string& profiles, bool listen_inputs = false) {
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
    track_reader_ = node_->reader(tt, radreg::dds::Stream::kTracks, &lt_, 2000);
    node_->reader(tb, radreg::dds::Stream::kState, &lb_);
    node_->reader(ts, radreg::dds::Stream::kState, &ls_);
    if (listen_inputs) {
      plot_reader_ = node_->reader(tp, radreg::dds::Stream::kSamples, &lp_, 5000);
      adsb_reader_ = node_->reader(ta, radreg::dds::Stream::kSamples, &la_, 5000);
    }
  }
  ~Probe() { node_.reset(); }

  /// Waits until radregd's inputs and its FilteredTrack output are matched both ways.
  bool wait_daemon(std::chrono::milliseconds t) {
    return radreg::dds::Node::wait_matched(plots_, 1, t) && radreg::dds::Node::wait_matched(adsb_, 1, t) &&
           radreg::dds::Node::wait_matched(track_reader_, 1, t);
  }
  void publish(const RadarPlot& p) {
    msg::RadarPlot m = radreg::dds::to_msg(p);
    plots_->write(&m);
  }
  void publish(const AdsbReport& a) {
    msg::AdsbReport m = radreg::dds::to_msg(a);
    adsb_->write(&m);
  }

  /// With listen_inputs: waits until n writers (besides this probe's own) match both input topics.
  bool wait_input_writers(int n, std::chrono::milliseconds t) {
    return plot_reader_ && adsb_reader_ && radreg::dds::Node::wait_matched(plot_reader_, n + 1, t) &&
           radreg::dds::Node::wait_matched(adsb_reader_, n + 1, t);
  }
  /// With listen_inputs: the RadarPlot / AdsbReport samples received, in arrival order.
  std::vector<RadarPlot> plots() {
    std::lock_guard lk(mu_);
    return plots_in_;
  }
  std::vector<AdsbReport> adsb_reports() {
    std::lock_guard lk(mu_);
    return adsb_in_;
  }

  void clear() {
    std::lock_guard lk(mu_);
    plots_in_.clear();
    adsb_in_.clear();
    tracks_.clear();
    track_arrivals_.clear();
    biases_.clear();
    has_status_ = false;
  }
  std::vector<FilteredTrack> tracks() {
    std::lock_guard lk(mu_);
    return tracks_;
  }
  /// When each of tracks() arrived (steady clock), same order.
  std::vector<std::chrono::steady_clock::time_point> track_arrivals() {
    std::lock_guard lk(mu_);
    return track_arrivals_;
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
  /// The counter in the latest DaemonStatus; ~0 when it does not carry it (or none arrived).
  std::uint64_t counter(Counter c) {
    std::lock_guard lk(mu_);
    return radreg::dds::find_counter(status_, c).value_or(~0ULL);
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
  using L = radreg::dds::SampleListener<Msg, Fn>;
  using TrackFn = std::function<void(const msg::FilteredTrack&)>;
  using BiasFn = std::function<void(const msg::BiasEstimate&)>;
  using StatusFn = std::function<void(const msg::DaemonStatus&)>;
  using PlotFn = std::function<void(const msg::RadarPlot&)>;
  using AdsbFn = std::function<void(const msg::AdsbReport&)>;

  std::mutex mu_;
  std::vector<FilteredTrack> tracks_;
  std::vector<std::chrono::steady_clock::time_point> track_arrivals_;
  std::vector<BiasEstimate> biases_;
  std::vector<RadarPlot> plots_in_;
  std::vector<AdsbReport> adsb_in_;
  msg::DaemonStatus status_;
  bool has_status_ = false;
  L<msg::FilteredTrack, TrackFn> lt_{[this](const msg::FilteredTrack& m) {
    std::lock_guard lk(mu_);
    tracks_.push_back(radreg::dds::from_msg(m));
    track_arrivals_.push_back(std::chrono::steady_clock::now());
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
  L<msg::RadarPlot, PlotFn> lp_{[this](const msg::RadarPlot& m) {
    std::lock_guard lk(mu_);
    plots_in_.push_back(radreg::dds::from_msg(m));
  }};
  L<msg::AdsbReport, AdsbFn> la_{[this](const msg::AdsbReport& m) {
    std::lock_guard lk(mu_);
    adsb_in_.push_back(radreg::dds::from_msg(m));
  }};
  std::unique_ptr<radreg::dds::Node> node_;
  radreg::dds::fdds::DataReader* plot_reader_ = nullptr;
  radreg::dds::fdds::DataReader* adsb_reader_ = nullptr;
  radreg::dds::fdds::DataReader* track_reader_ = nullptr;
  radreg::dds::fdds::DataWriter* plots_ = nullptr;
  radreg::dds::fdds::DataWriter* adsb_ = nullptr;
};

}  // namespace radreg::test
