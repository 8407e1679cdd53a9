#include "service.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <systemd/sd-daemon.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cmath>
#include <ctime>

#include "io/json_reader.hpp"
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

Service::Service(DaemonConfig cfg) : cfg_(std::move(cfg)) {
  live_.store(live_from(cfg_));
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
  w_track_ = node_->writer(t_track, Stream::kTracks, 1);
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

std::shared_ptr<const LiveSettings> Service::live_from(const DaemonConfig& c) {
  auto l = std::make_shared<LiveSettings>();
  l->input = c.input;
  l->wall_clock = c.input.time_reference == "wall";
  l->status_period_s = c.status_period_s;
  l->max_age_s = c.bias.max_age_s;
  l->recompute_interval_s = c.bias.recompute_interval_s;
  l->min_new_pairs = c.bias.min_new_pairs;
  return l;
}

TimeWindow Service::time_window(const LiveSettings& l) const {
  TimeWindow w;
  w.max_future_s = l.input.max_future_s;
  w.max_past_s = l.input.max_past_s;
  if (l.wall_clock) {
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
  const auto live = live_.load(std::memory_order_acquire);
  Reject r = check_plot(p, time_window(*live), live->input.max_range_m);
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
}

void Service::on_adsb(const msg::AdsbReport& m) {
  adsb_.received.fetch_add(1, std::memory_order_relaxed);
  const AdsbReport a = dds::from_msg(m);
  const Reject r = check_adsb(a, time_window(*live_.load(std::memory_order_acquire)));
  if (r != Reject::kNone) return reject(adsb_, r, "ADS-B report of " + std::to_string(a.icao24));
  for (auto& [id, radar] : radars_) radar->engine->on_adsb(a);
  adsb_.accepted.fetch_add(1, std::memory_order_relaxed);
  note_time(a.time);
}

namespace {
/// The worker yields the CPU to the hot path (the listener threads) when both want it.
constexpr int kWorkerNice = 5;
void lower_this_thread_priority() {
  // A real-time policy given to the whole process (systemd CPUSchedulingPolicy=, chrt) is for the
  // DDS threads of the hot path: the worker goes back to the normal policy, then below the rest.
  const sched_param normal{};
  if (sched_getscheduler(0) != SCHED_OTHER && sched_setscheduler(0, SCHED_OTHER, &normal) != 0)
    log::warn("cannot move the bias worker off the real-time policy");
  errno = 0;
  const int base = getpriority(PRIO_PROCESS, 0);
  if (errno == 0 && setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), std::min(19, base + kWorkerNice)) != 0)
    log::warn("cannot lower the bias worker's priority; it competes with the hot path");
}
}  // namespace

void Service::worker_loop() {
  pthread_setname_np(pthread_self(), "radreg-worker");  // as top -H and /proc/PID/task/*/comm show it
  lower_this_thread_priority();
  std::map<SensorId, std::chrono::steady_clock::time_point> last;
  while (!stop_) {
    const auto live = live_.load(std::memory_order_acquire);
    const auto interval = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(live->recompute_interval_s));
    worker_heartbeat_ns_ = std::chrono::steady_clock::now().time_since_epoch().count();
    {
      std::unique_lock lk(worker_mu_);
      worker_cv_.wait_for(lk, std::min<std::chrono::steady_clock::duration>(interval / 4, std::chrono::milliseconds(250)));
    }
    if (stop_) break;
    for (auto& [id, radar] : radars_) {
      RadarEngine& e = *radar->engine;
      // Association keeps up with the input at every wake-up; the estimate (whose cost grows with
      // the window, not with the input rate) runs once per interval, or after min_new_pairs new
      // plots but then at most every quarter interval, whatever the input rate.
      e.associate();
      const auto now = std::chrono::steady_clock::now();
      const auto since = now - last[id];
      const std::size_t fresh = e.new_plots();
      if (fresh == 0 || (since < interval && (fresh < live->min_new_pairs || since < interval / 4))) continue;
      last[id] = now;
      bias_attempts_.fetch_add(1, std::memory_order_relaxed);
      const WorkerResult res = e.recompute_bias();
      if (res.accepted) {
        save_state_now();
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
  {
    std::uint64_t started = 0, ended[5] = {};
    for (auto& [id, radar] : radars_) {
      started += radar->engine->associations_started();
      for (int k = 1; k < 5; ++k) ended[k] += radar->engine->associations_ended(static_cast<AssociationEndReason>(k));
    }
    add("association.started", started);
    add("association.ended.tmp_below_threshold", ended[1]);
    add("association.ended.other_flight_wins", ended[2]);
    add("association.ended.flight_taken", ended[3]);
    add("association.ended.track_timeout", ended[4]);
    std::uint64_t dropped = 0;
    for (auto& [id, radar] : radars_) dropped += radar->engine->inbox_dropped();
    add("association.inbox_dropped", dropped);
  }
  add("state.saved", state_saved_.load());
  add("state.save_errors", state_save_errors_.load());
  add("state.restored", state_restored_.load());
  add("state.ignored", state_ignored_.load());
  add("config.reloads", reloads_.load());
  add("config.reload_errors", reload_errors_.load());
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
    ss.bias_stale(age > live_.load()->max_age_s);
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

void Service::restore_state() {
  if (cfg_.state_dir.empty()) return;
  const LoadedState st = load_state(cfg_.state_dir, cfg_.radars);
  for (const auto& p : st.problems) {
    log::warn(p);
    state_ignored_.fetch_add(1);
  }
  for (const auto& [id, saved] : st.entries) {
    auto snap = std::make_shared<BiasSnapshot>();
    snap->estimate = saved.estimate;
    snap->noise = saved.noise;
    radars_.at(id)->engine->install(snap);
    state_restored_.fetch_add(1);
    log::notice("radar " + std::to_string(id) + ": restored bias v" + std::to_string(saved.estimate.version) + " (" +
                saved.estimate.method + ") from " + state_file(cfg_.state_dir));
    const msg::BiasEstimate m = dds::to_msg(saved.estimate);
    if (w_bias_->write(const_cast<msg::BiasEstimate*>(&m))) bias_published_.fetch_add(1);
  }
}

void Service::save_state_now() {
  if (cfg_.state_dir.empty()) return;
  std::map<SensorId, SavedBias> entries;
  for (auto& [id, radar] : radars_) {
    const auto b = radar->engine->bias();
    if (b->estimate.version == 0) continue;
    entries[id] = SavedBias{b->estimate, b->noise, radar->engine->radar().site};
  }
  if (entries.empty()) return;
  std::lock_guard lk(state_mu_);
  try {
    save_state(cfg_.state_dir, entries);
    state_saved_.fetch_add(1);
  } catch (const std::exception& e) {
    state_save_errors_.fetch_add(1);
    log::err(std::string("cannot save state: ") + e.what());
  }
}

void Service::reload_config() {
  try {
    DaemonConfig n = load_config(cfg_.source_file);
    bool same_radars = n.radars.size() == cfg_.radars.size();
    for (std::size_t i = 0; same_radars && i < n.radars.size(); ++i)
      same_radars = n.radars[i].id == cfg_.radars[i].id && n.radars[i].site.lat_deg == cfg_.radars[i].site.lat_deg &&
                    n.radars[i].site.lon_deg == cfg_.radars[i].site.lon_deg &&
                    n.radars[i].site.height_m == cfg_.radars[i].site.height_m &&
                    n.radars[i].scan_period_s == cfg_.radars[i].scan_period_s;
    const bool same_dds = n.dds.domain_id == cfg_.dds.domain_id && n.dds.profiles_file == cfg_.dds.profiles_file &&
                          n.dds.participant_profile == cfg_.dds.participant_profile && n.instance == cfg_.instance;
    if (!same_radars || !same_dds || n.state_dir != cfg_.state_dir || n.filter.cv.q_horizontal != cfg_.filter.cv.q_horizontal ||
        n.filter.cv.q_vertical != cfg_.filter.cv.q_vertical || n.filter.track_timeout_s != cfg_.filter.track_timeout_s) {
      reload_errors_.fetch_add(1);
      log::warn("SIGHUP: " + cfg_.source_file +
                " changes radars, DDS, filter or state settings, which need a restart; nothing applied");
      return;
    }
    // what can change live: input checks, bias scheduling and staleness, status period
    live_.store(live_from(n), std::memory_order_release);
    reloads_.fetch_add(1);
    log::notice("SIGHUP: reloaded " + cfg_.source_file + " (input checks, bias schedule, status period)");
  } catch (const ConfigError& e) {
    reload_errors_.fetch_add(1);
    log::err(std::string("SIGHUP: configuration not reloaded: ") + e.what());
  }
}

bool Service::healthy() const {
  const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
  const double limit_s = std::max(5.0, 3.0 * live_.load()->recompute_interval_s);
  return static_cast<double>(now - worker_heartbeat_ns_.load()) < limit_s * 1e9;
}

int Service::run() {
  started_ = std::chrono::steady_clock::now();
  worker_heartbeat_ns_ = started_.time_since_epoch().count();
  restore_state();
  worker_ = std::thread([this] { worker_loop(); });
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  sd_notify(0, "READY=1\nSTATUS=running");
  log::notice(cfg_.instance + ": running on DDS domain " + std::to_string(cfg_.dds.domain_id) + " with " +
              std::to_string(radars_.size()) + " radar(s)");
  bool was_healthy = true;
  for (;;) {
    const double period = live_.load()->status_period_s;
    const timespec ts{static_cast<time_t>(period), static_cast<long>((period - std::floor(period)) * 1e9)};
    siginfo_t info;
    const int sig = sigtimedwait(&set, &info, &ts);
    if (sig == SIGINT || sig == SIGTERM) {
      log::notice(std::string("received ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") + ", stopping");
      break;
    }
    if (sig == SIGHUP) reload_config();
    publish_status();
    const bool ok = healthy();
    if (ok) sd_notify(0, "WATCHDOG=1");  // withheld while unhealthy: systemd restarts us
    if (ok != was_healthy) {
      (ok ? log::notice : log::err)(ok ? "healthy again" : "bias worker stalled: withholding the watchdog");
      sd_notify(0, ok ? "STATUS=running" : "STATUS=bias worker stalled");
      was_healthy = ok;
    }
  }
  sd_notify(0, "STOPPING=1");
  stop_ = true;
  worker_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  save_state_now();
  publish_status();
  return 0;
}

}  // namespace radreg
