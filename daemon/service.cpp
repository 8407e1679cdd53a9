#include "service.hpp"

#include <systemd/sd-daemon.h>

#include <algorithm>
#include <csignal>
#include <cmath>
#include <ctime>

#include "dds/adapter.hpp"
#include "radregPubSubTypes.h"

namespace radreg {

namespace {
double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

template <class Msg, class Fn>
class TakeAll : public dds::fdds::DataReaderListener {
 public:
  explicit TakeAll(Fn fn) : fn_(std::move(fn)) {}
  void on_data_available(dds::fdds::DataReader* r) override {
    dds::fdds::SampleInfo info;
    while (r->take_next_sample(&msg_, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) fn_(msg_);
    }
  }

 private:
  Fn fn_;
  Msg msg_;
};
template <class Msg, class Fn>
std::unique_ptr<dds::fdds::DataReaderListener> take_all(Fn fn) {
  return std::make_unique<TakeAll<Msg, Fn>>(std::move(fn));
}
}  // namespace

void LatencyRecorder::add(double us) {
  std::lock_guard lk(mu_);
  if (v_.size() < 1000000) v_.push_back(us);
}

std::array<double, 3> LatencyRecorder::take() {
  std::vector<double> v;
  {
    std::lock_guard lk(mu_);
    v.swap(v_);
  }
  if (v.empty()) return {0, 0, 0};
  std::sort(v.begin(), v.end());
  auto q = [&](double p) { return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))]; };
  return {q(0.5), q(0.99), v.back()};
}

Service::Service(DaemonConfig cfg) : cfg_(std::move(cfg)) {
  for (const auto& rc : cfg_.radars) {
    auto r = std::make_unique<Radar>();
    r->engine = std::make_unique<RadarEngine>(rc, cfg_);
    radars_.emplace(rc.id, std::move(r));
  }
  dds::NodeOptions o;
  o.domain_id = cfg_.dds.domain_id;
  o.profiles_file = cfg_.dds.profiles_file;
  o.participant_profile = cfg_.dds.participant_profile;
  o.name = cfg_.instance;
  node_ = std::make_unique<dds::Node>(o);
  using dds::Stream;
  auto* t_plot = node_->topic(dds::kTopicRadarPlot, dds::fdds::TypeSupport(new msg::RadarPlotPubSubType()));
  auto* t_adsb = node_->topic(dds::kTopicAdsbReport, dds::fdds::TypeSupport(new msg::AdsbReportPubSubType()));
  auto* t_track = node_->topic(dds::kTopicFilteredTrack, dds::fdds::TypeSupport(new msg::FilteredTrackPubSubType()));
  auto* t_bias = node_->topic(dds::kTopicBiasEstimate, dds::fdds::TypeSupport(new msg::BiasEstimatePubSubType()));
  auto* t_status = node_->topic(dds::kTopicDaemonStatus, dds::fdds::TypeSupport(new msg::DaemonStatusPubSubType()));
  w_track_ = node_->writer(t_track, Stream::kSamples, 64);
  w_bias_ = node_->writer(t_bias, Stream::kState);
  w_status_ = node_->writer(t_status, Stream::kState);
  l_plot_ = take_all<msg::RadarPlot>([this](const msg::RadarPlot& m) {
    on_plot(m, wall_now(), std::chrono::steady_clock::now());
  });
  l_adsb_ = take_all<msg::AdsbReport>([this](const msg::AdsbReport& m) { on_adsb(m); });
  node_->reader(t_plot, Stream::kSamples, l_plot_.get(), 5000);
  node_->reader(t_adsb, Stream::kSamples, l_adsb_.get(), 5000);
}

Service::~Service() {
  stop_ = true;
  worker_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  node_.reset();  // stops the listeners before the engines go
}

TimeWindow Service::time_window() const {
  TimeWindow w;
  w.max_future_s = cfg_.input.max_future_s;
  w.max_past_s = cfg_.input.max_past_s;
  if (cfg_.input.time_reference == "wall") {
    w.reference = wall_now();
  } else {
    const double d = data_clock_.load(std::memory_order_relaxed);
    // before the first sample every time is acceptable
    w.reference = d;
    if (d == 0.0) w.max_future_s = w.max_past_s = 1e300;
  }
  return w;
}

void Service::note_time(double t) {
  double cur = data_clock_.load(std::memory_order_relaxed);
  while (t > cur && !data_clock_.compare_exchange_weak(cur, t, std::memory_order_relaxed)) {
  }
}

void Service::reject(TopicCounters& c, Reject r, const std::string& detail) {
  c.rejected[static_cast<std::size_t>(r)].fetch_add(1, std::memory_order_relaxed);
  bad_input_log_.warn(std::string(reject_name(r)), "rejected " + detail + ": " + std::string(reject_name(r)));
}

void Service::on_plot(const msg::RadarPlot& m, double received_unix_s, std::chrono::steady_clock::time_point t0) {
  plots_.received.fetch_add(1, std::memory_order_relaxed);
  const RadarPlot p = dds::from_msg(m);
  Reject r = check_plot(p, time_window(), cfg_.input.max_range_m);
  if (r != Reject::kNone) return reject(plots_, r, "plot of sensor " + std::to_string(p.sensor));
  const auto it = radars_.find(p.sensor);
  if (it == radars_.end()) return reject(plots_, Reject::kUnknownSensor, "plot of sensor " + std::to_string(p.sensor));
  if (!p.has_track_number)
    return reject(plots_, Reject::kNoTrackNumber, "plot of sensor " + std::to_string(p.sensor));
  FilteredTrack ft;
  bool ok;
  {
    std::lock_guard lk(it->second->hot_mu);
    ok = it->second->engine->on_plot(p, ft, r);
  }
  if (!ok) return reject(plots_, r, "plot of sensor " + std::to_string(p.sensor) + " track " + std::to_string(p.track_number));
  plots_.accepted.fetch_add(1, std::memory_order_relaxed);
  note_time(p.time);
  thread_local msg::FilteredTrack out;
  dds::to_msg(ft, received_unix_s, out);
  if (w_track_->write(&out)) tracks_published_.fetch_add(1, std::memory_order_relaxed);
  latency_.add(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  if (it->second->engine->new_plots() >= cfg_.bias.min_new_pairs) worker_cv_.notify_one();
}

void Service::on_adsb(const msg::AdsbReport& m) {
  adsb_.received.fetch_add(1, std::memory_order_relaxed);
  const AdsbReport a = dds::from_msg(m);
  const Reject r = check_adsb(a, time_window());
  if (r != Reject::kNone) return reject(adsb_, r, "ADS-B report of " + std::to_string(a.icao24));
  for (auto& [id, radar] : radars_) radar->engine->on_adsb(a);
  adsb_.accepted.fetch_add(1, std::memory_order_relaxed);
  note_time(a.time);
}

void Service::worker_loop() {
  const auto interval = std::chrono::duration<double>(cfg_.bias.recompute_interval_s);
  std::map<SensorId, std::chrono::steady_clock::time_point> last;
  while (!stop_) {
    {
      std::unique_lock lk(worker_mu_);
      worker_cv_.wait_for(lk, std::chrono::duration_cast<std::chrono::milliseconds>(interval) / 4);
    }
    if (stop_) break;
    for (auto& [id, radar] : radars_) {
      RadarEngine& e = *radar->engine;
      const auto now = std::chrono::steady_clock::now();
      const bool due = now - last[id] >= interval;
      if (e.new_plots() == 0 || (!due && e.new_plots() < cfg_.bias.min_new_pairs)) continue;
      last[id] = now;
      bias_attempts_.fetch_add(1, std::memory_order_relaxed);
      const WorkerResult res = e.recompute_bias();
      if (res.accepted) {
        const msg::BiasEstimate m = dds::to_msg(e.bias()->estimate);
        if (w_bias_->write(const_cast<msg::BiasEstimate*>(&m))) bias_published_.fetch_add(1, std::memory_order_relaxed);
        log::info("radar " + std::to_string(id) + ": bias v" + std::to_string(m.version()) + " from " +
                  std::to_string(res.pairs) + " pairs, residual " + std::to_string(m.residual_before_m()) + " -> " +
                  std::to_string(m.residual_after_m()) + " m");
      } else if (res.attempted) {
        bias_rejected_by_guard_.fetch_add(1, std::memory_order_relaxed);
      }
    }
  }
}

void Service::publish_status() {
  msg::DaemonStatus s;
  s.instance(cfg_.instance);
  const double now = wall_now();
  s.time_unix_s(now);
  s.uptime_s(std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count());
  auto add = [&](const std::string& name, std::uint64_t v) {
    msg::Counter c;
    c.name(name.substr(0, 48));
    c.value(v);
    s.counters().push_back(c);
  };
  for (auto [name, c] : {std::pair<const char*, TopicCounters*>{"plot", &plots_}, {"adsb", &adsb_}}) {
    add(std::string(name) + ".received", c->received.load());
    add(std::string(name) + ".accepted", c->accepted.load());
    for (std::size_t r = 1; r < c->rejected.size(); ++r)
      add(std::string(name) + ".rejected." + std::string(reject_name(static_cast<Reject>(r))), c->rejected[r].load());
  }
  add("track.published", tracks_published_.load());
  add("bias.published", bias_published_.load());
  add("bias.attempts", bias_attempts_.load());
  add("bias.rejected_by_guard", bias_rejected_by_guard_.load());
  add("status.published", status_published_.load());
  s.queue_depth(0);  // samples are processed in the DDS listener: no daemon-side queue
  const auto lat = latency_.take();
  s.latency_p50_us(lat[0]);
  s.latency_p99_us(lat[1]);
  s.latency_max_us(lat[2]);
  for (auto& [id, radar] : radars_) {
    const RadarEngine& e = *radar->engine;
    const auto b = e.bias();
    msg::SensorStatus ss;
    ss.sensor_id(id);
    ss.bias_version(b->estimate.version);
    const double data_now = e.latest_time();
    const double age = b->estimate.version == 0 ? -1.0 : std::max(0.0, data_now - b->estimate.computed);
    ss.bias_age_s(age);
    ss.bias_stale(age > cfg_.bias.max_age_s);
    ss.adsb_traffic(e.latest_adsb_time() > 0 && data_now - e.latest_adsb_time() < 60.0 && !b->associations.empty());
    ss.tracks(static_cast<std::uint32_t>(e.track_count()));
    ss.associated_tracks(static_cast<std::uint32_t>(b->associations.size()));
    double tmp = 0;
    for (const auto& [tn, v] : b->tmp) tmp += v;
    ss.mean_tmp(b->tmp.empty() ? 0.0 : tmp / static_cast<double>(b->tmp.size()));
    s.sensors().push_back(ss);
  }
  if (w_status_->write(&s)) status_published_.fetch_add(1, std::memory_order_relaxed);
}

int Service::run() {
  started_ = std::chrono::steady_clock::now();
  worker_ = std::thread([this] { worker_loop(); });
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  sd_notify(0, "READY=1\nSTATUS=running");
  log::notice(cfg_.instance + ": running on DDS domain " + std::to_string(cfg_.dds.domain_id) + " with " +
              std::to_string(radars_.size()) + " radar(s)");
  const double period = cfg_.status_period_s;
  timespec ts{static_cast<time_t>(period), static_cast<long>((period - std::floor(period)) * 1e9)};
  for (;;) {
    siginfo_t info;
    const int sig = sigtimedwait(&set, &info, &ts);
    if (sig == SIGINT || sig == SIGTERM) {
      log::notice(std::string("received ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") + ", stopping");
      break;
    }
    if (sig == SIGHUP) log::warn("SIGHUP: configuration reload is not supported yet; restart radregd to apply changes");
    publish_status();
    sd_notify(0, "WATCHDOG=1");
  }
  sd_notify(0, "STOPPING=1");
  stop_ = true;
  worker_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  publish_status();
  return 0;
}

}  // namespace radreg
