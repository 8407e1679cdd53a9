#include "bench_node.hpp"

#include <cmath>
#include <thread>

#include "dds/adapter.hpp"
#include "dds/reader.hpp"
#include "dds/status.hpp"
#include "radregPubSubTypes.h"
#include "stats.hpp"

namespace radreg::bench {

namespace rdds = radreg::dds;

Bench::Bench(int domain, const std::string& profiles, const std::string& participant_profile) {
  rdds::NodeOptions o;
  o.domain_id = domain;
  o.profiles_file = profiles;
  o.participant_profile = participant_profile;
  o.name = "radreg-bench";
  node_ = std::make_unique<rdds::Node>(o);
  using fdds::TypeSupport;
  auto* tp = node_->topic(rdds::kTopicRadarPlot, TypeSupport(new msg::RadarPlotPubSubType()));
  auto* ta = node_->topic(rdds::kTopicAdsbReport, TypeSupport(new msg::AdsbReportPubSubType()));
  auto* tt = node_->topic(rdds::kTopicFilteredTrack, TypeSupport(new msg::FilteredTrackPubSubType()));
  auto* tb = node_->topic(rdds::kTopicBiasEstimate, TypeSupport(new msg::BiasEstimatePubSubType()));
  auto* ts = node_->topic(rdds::kTopicDaemonStatus, TypeSupport(new msg::DaemonStatusPubSubType()));
  auto* tping = node_->topic(kTopicPing, TypeSupport(new msg::RadarPlotPubSubType()));
  auto* tpong = node_->topic(kTopicPong, TypeSupport(new msg::RadarPlotPubSubType()));
  // the same writers as radreg-sim and the integration probe
  w_plot_ = node_->writer(tp, rdds::Stream::kSamples, 5000);
  w_adsb_ = node_->writer(ta, rdds::Stream::kSamples, 5000);
  w_ping_ = node_->writer(tping, rdds::Stream::kSamples, 5000);
  l_track_ = rdds::make_listener<msg::FilteredTrack>([this](const msg::FilteredTrack& m) { matcher.received(m, now_ns()); });
  l_status_ = rdds::make_listener<msg::DaemonStatus>([this](const msg::DaemonStatus& m) { on_status(m); });
  l_bias_ = rdds::make_listener<msg::BiasEstimate>([this](const msg::BiasEstimate& m) { on_bias(m); });
  l_pong_ = rdds::make_listener<msg::RadarPlot>([this](const msg::RadarPlot& m) { on_pong(m); });
  // FilteredTrack: radregd's QoS (best-effort, volatile, keep-last per track) with no limit on
  // instances: one bench process sees several radregd runs, each with its own set of tracks
  {
    fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
    q.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
    q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = 64;
    q.resource_limits().max_instances = 0;
    q.resource_limits().max_samples_per_instance = 64;
    q.resource_limits().max_samples = 0;
    q.resource_limits().allocated_samples = 100;
    q.data_sharing().off();  // as every radreg endpoint (daemon/dds/node.cpp)
    sub_ = node_->participant()->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    r_track_ = sub_ ? sub_->create_datareader(tt, q, l_track_.get(), rdds::listener_mask()) : nullptr;
    if (!r_track_) throw rdds::DdsError("cannot create the FilteredTrack reader");
  }
  node_->reader(ts, rdds::Stream::kState, l_status_.get());
  node_->reader(tb, rdds::Stream::kState, l_bias_.get());
  // the ping goes as a plot into radregd (reliable), the pong comes back as a FilteredTrack
  // (best-effort): the bare round trip has radregd's QoS on both hops
  r_pong_ = node_->reader(tpong, rdds::Stream::kTracks, l_pong_.get(), 5000);
}

Bench::~Bench() { node_.reset(); }

void Bench::expect_instance(const std::string& name) {
  std::lock_guard lk(mu_);
  instance_ = name;
  status_.reset();
  statuses_.clear();
  biases_.clear();
  bias_count_ = 0;
}

bool Bench::wait_daemon(std::chrono::milliseconds t) {
  const auto end = Clock::now() + t;
  while (Clock::now() < end) {
    fdds::PublicationMatchedStatus a, b;
    fdds::SubscriptionMatchedStatus c;
    w_plot_->get_publication_matched_status(a);
    w_adsb_->get_publication_matched_status(b);
    r_track_->get_subscription_matched_status(c);
    bool st;
    {
      std::lock_guard lk(mu_);
      st = status_.has_value();
    }
    // >= 1: a radregd killed before may still count until its DDS lease expires
    if (a.current_count >= 1 && b.current_count >= 1 && c.current_count >= 1 && st) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

void Bench::wait_no_daemon(std::chrono::milliseconds t) {
  const auto end = Clock::now() + t;
  while (Clock::now() < end) {
    fdds::PublicationMatchedStatus a;
    w_plot_->get_publication_matched_status(a);
    if (a.current_count == 0) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

std::optional<msg::DaemonStatus> Bench::status() {
  std::lock_guard lk(mu_);
  return status_;
}

std::uint64_t Bench::counter(Counter c) {
  std::lock_guard lk(mu_);
  return status_ ? rdds::find_counter(*status_, c).value_or(0) : 0;
}

bool Bench::wait_counter(Counter c, std::uint64_t v, std::chrono::milliseconds t) {
  const auto end = Clock::now() + t;
  while (Clock::now() < end) {
    if (counter(c) >= v) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return counter(c) >= v;
}

std::vector<std::array<double, 3>> Bench::take_daemon_latency() {
  std::lock_guard lk(mu_);
  std::vector<std::array<double, 3>> v;
  v.swap(statuses_);
  return v;
}

std::map<SensorId, BiasEstimate> Bench::biases(std::size_t* count) {
  std::lock_guard lk(mu_);
  if (count) *count = bias_count_;
  return biases_;
}

void Bench::publish(const RadarPlot& p) {
  msg::RadarPlot m = rdds::to_msg(p);
  w_plot_->write(&m);
}
void Bench::publish(const AdsbReport& a) {
  msg::AdsbReport m = rdds::to_msg(a);
  w_adsb_->write(&m);
}

bool Bench::wait_pong_peer(std::chrono::milliseconds t) {
  return rdds::Node::wait_matched(w_ping_, 1, t) && rdds::Node::wait_matched(r_pong_, 1, t);
}

double Bench::ping(std::uint32_t seq, const msg::RadarPlot& proto) {
  msg::RadarPlot m = proto;
  m.track_number(seq);
  std::unique_lock lk(pong_mu_);
  const std::int64_t t0 = now_ns();
  lk.unlock();
  w_ping_->write(&m);
  lk.lock();
  if (!pong_cv_.wait_for(lk, std::chrono::seconds(1), [&] { return pong_seq_ == seq; })) return NAN;
  return static_cast<double>(pong_ns_ - t0) / 1e3;
}

void Bench::on_pong(const msg::RadarPlot& m) {
  const std::int64_t t = now_ns();
  {
    std::lock_guard lk(pong_mu_);
    pong_seq_ = m.track_number();
    pong_ns_ = t;
  }
  pong_cv_.notify_one();
}

void Bench::on_status(const msg::DaemonStatus& m) {
  std::lock_guard lk(mu_);
  if (m.instance().to_string() != instance_) return;
  status_ = m;
  if (m.latency_max_us() > 0) statuses_.push_back({m.latency_p50_us(), m.latency_p99_us(), m.latency_max_us()});
}

void Bench::on_bias(const msg::BiasEstimate& m) {
  std::lock_guard lk(mu_);
  ++bias_count_;
  biases_[m.sensor_id()] = rdds::from_msg(m);
}

}  // namespace radreg::bench
