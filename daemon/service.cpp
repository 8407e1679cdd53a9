#include "service.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <systemd/sd-daemon.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <csignal>
#include <cmath>
#include <ctime>
#include <utility>

#include "io/json_reader.hpp"
#include "dds/adapter.hpp"
#include "dds/reader.hpp"
#include "radregPubSubTypes.h"

namespace radreg {

namespace {
double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

Service::Service(DaemonConfig cfg)
    : cfg_(std::move(cfg)),
      data_clock_(DataClock::Config{4096}) {
  live_.store(std::make_shared<const LiveSettings>(cfg_.live));
  const RestartSettings& rs = cfg_.restart;
  for (const auto& rc : rs.radars) {
    auto r = std::make_unique<Radar>();
    r->engine = std::make_unique<RadarEngine>(rc, rs.filter, rs.bias);
    radars_.emplace(rc.id, std::move(r));
  }
  dds::NodeOptions o;
  o.domain_id = rs.dds.domain_id;
  o.profiles_file = rs.dds.profiles_file;
  o.participant_profile = rs.dds.participant_profile;
  o.name = rs.instance;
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
  l_plot_ = dds::make_listener<msg::RadarPlot>([this](const msg::RadarPlot& m) {
    on_plot(m, wall_now(), std::chrono::steady_clock::now());
  });
  l_adsb_ = dds::make_listener<msg::AdsbReport>([this](const msg::AdsbReport& m) { on_adsb(m); });
  node_->reader(t_plot, Stream::kSamples, l_plot_.get(), 5000);
  node_->reader(t_adsb, Stream::kSamples, l_adsb_.get(), 5000);
}

Service::~Service() {
  stop_ = true;
  worker_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  node_.reset();  // stops the listeners before the engines go
}

TimeWindow Service::time_window(const LiveSettings& l) const {
  TimeWindow w;
  w.max_future_s = l.input.max_future_s;
  w.max_past_s = l.input.max_past_s;
  if (l.input.time_reference == TimeReference::kWall) {
    w.reference = wall_now();
  } else {
    // before the first sample every time is acceptable
    w.reference = data_clock_.now();
    if (!data_clock_.ready()) w.max_future_s = w.max_past_s = 1e300;
  }
  return w;
}

void Service::note_time(std::uint64_t source, double t) {
  if (live_.load(std::memory_order_acquire)->input.time_reference == TimeReference::kData) data_clock_.note(source, t);
}

void Service::reject(Counter c, Reject r, const std::string& detail) {
  counters_.add(c);
  bad_input_log_.warn(std::string(reject_name(r)), "rejected " + detail + ": " + std::string(reject_name(r)));
}

void Service::on_plot(const msg::RadarPlot& m, double received_unix_s, std::chrono::steady_clock::time_point t0) {
  counters_.add(Counter::kPlotReceived);
  const RadarPlot p = dds::from_msg(m);
  const auto live = live_.load(std::memory_order_acquire);
  // every plot of a configured radar tells the data clock its time, accepted or not (the
  // clock is a median over sources: a lying sample cannot move it)
  if (radars_.count(p.sensor)) note_time(DataClock::radar_source(p.sensor), p.time);
  Reject r = check_plot(p, time_window(*live), live->input.max_range_m);
  if (r != Reject::kNone) return reject(plot_rejected(r), r, "plot of sensor " + std::to_string(p.sensor));
  const auto it = radars_.find(p.sensor);
  if (it == radars_.end()) return reject(plot_rejected(Reject::kUnknownSensor), Reject::kUnknownSensor, "plot of sensor " + std::to_string(p.sensor));
  if (!p.has_track_number && it->second->engine->radar().track_numbers == NumberingPolicy::kRadar)
    return reject(plot_rejected(Reject::kNoTrackNumber), Reject::kNoTrackNumber, "plot of sensor " + std::to_string(p.sensor));
  FilteredTrack ft;
  PlotOutcome outcome;
  {
    std::lock_guard lk(it->second->hot_mu);
    outcome = it->second->engine->on_plot(p, ft, r);
    it->second->engine->drain_ended([&](TrackNumber n) { end_track(p.sensor, n); });
  }
  if (outcome == PlotOutcome::kRefused)
    return reject(plot_rejected(r), r, "plot of sensor " + std::to_string(p.sensor) + " track " + std::to_string(p.track_number));
  counters_.add(Counter::kPlotAccepted);
  if (outcome == PlotOutcome::kHeld) {
    counters_.add(Counter::kPlotHeld);
    return;
  }
  thread_local msg::FilteredTrack out;
  dds::to_msg(ft, received_unix_s, out);
  if (w_track_->write(&out)) {
    counters_.add(Counter::kTrackPublished);
  } else {
    // e.g. the writer's instance limit: counted and logged, never silent
    counters_.add(Counter::kTrackWriteRefused);
    bad_input_log_.warn("track_write_refused", "FilteredTrack of sensor " + std::to_string(p.sensor) + " track " +
                                                   std::to_string(ft.track_number) + " refused by the DDS writer");
  }
  latency_.add(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
}

void Service::end_track(SensorId sensor, TrackNumber number) {
  // the track ended (deleted by the tracker): its instance is unregistered, so the writer frees
  // it (max_instances bounds the live tracks, not every number ever seen) and, with the default
  // autodispose_unregistered_instances, readers learn that the track is gone (NOT_ALIVE_DISPOSED)
  thread_local msg::FilteredTrack key;
  key.sensor_id(sensor);
  key.track_number(number);
  const bool ok = w_track_->unregister_instance(&key, dds::fdds::HANDLE_NIL) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  counters_.add(ok ? Counter::kTrackEnded : Counter::kTrackUnregisterErrors);
}

void Service::on_adsb(const msg::AdsbReport& m) {
  counters_.add(Counter::kAdsbReceived);
  const AdsbReport a = dds::from_msg(m);
  if (a.icao24 <= kMaxAddress) note_time(DataClock::adsb_source(a.icao24), a.time);
  const Reject r = check_adsb(a, time_window(*live_.load(std::memory_order_acquire)));
  if (r != Reject::kNone) return reject(adsb_rejected(r), r, "ADS-B report of " + std::to_string(a.icao24));
  for (auto& [id, radar] : radars_) radar->engine->on_adsb(a);
  counters_.add(Counter::kAdsbAccepted);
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
        std::chrono::duration<double>(live->bias.recompute_interval_s));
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
      if (fresh == 0 || (since < interval && (fresh < live->bias.min_new_pairs || since < interval / 4))) continue;
      last[id] = now;
      counters_.add(Counter::kBiasAttempts);
      const WorkerResult res = e.recompute_bias();
      if (res.accepted) {
        save_state_now();
        const msg::BiasEstimate m = dds::to_msg(e.bias()->estimate);
        if (w_bias_->write(const_cast<msg::BiasEstimate*>(&m))) counters_.add(Counter::kBiasPublished);
        log::info("radar " + std::to_string(id) + ": bias v" + std::to_string(m.version()) + " from " +
                  std::to_string(res.pairs) + " pairs, residual " + std::to_string(m.residual_before_m()) + " -> " +
                  std::to_string(m.residual_after_m()) + " m; noise " + std::to_string(res.noise.noise.range_sigma_m) +
                  " m / " + std::to_string(res.noise.noise.azimuth_sigma_deg) + " deg / " +
                  std::to_string(res.noise.noise.elevation_sigma_deg) + " deg (range/azimuth/elevation from " +
                  std::string(res.noise.source.begin(), res.noise.source.end()) + ": n prior, t tracks, p ADS-B, c both)");
        if (!res.excluded.empty()) {
          std::string list;
          for (const auto& x : res.excluded) {
            char a[8];
            std::snprintf(a, sizeof a, "%06X", x.icao24 & 0xFFFFFFu);
            list += std::string(list.empty() ? "" : ", ") + a + " " + enum_name(kIntegrityReasonNames, x.reason);
          }
          log::info("radar " + std::to_string(id) + ": ADS-B integrity left " + std::to_string(res.excluded.size()) +
                    " flights (" + std::to_string(res.pairs_excluded) + " pairs) out of the window: " + list);
        }
      } else if (res.attempted) {
        counters_.add(Counter::kBiasRejectedByGuard);
      }
    }
  }
}

namespace {
/// The status counters that are a tracker's counts (TrackerStats), one row each.
constexpr std::pair<Counter, std::uint64_t TrackerStats::*> kTrackerCounters[] = {
    {Counter::kTrackRenumbered, &TrackerStats::renumbered},
    {Counter::kTrackTentative, &TrackerStats::tentative_started},
    {Counter::kTrackConfirmed, &TrackerStats::confirmed},
    {Counter::kTrackDeleted, &TrackerStats::own_deleted},
    {Counter::kTrackTentativeFailed, &TrackerStats::tentative_failed},
    {Counter::kTrackDuplicate, &TrackerStats::duplicates},
    {Counter::kTrackTentativeCapped, &TrackerStats::capped},
    {Counter::kTrackAddressConflict, &TrackerStats::address_conflicts},
    {Counter::kTrackManoeuvreGated, &TrackerStats::manoeuvre_gated},
    {Counter::kTrackIdentityDoubts, &TrackerStats::identity_doubts},
    {Counter::kTrackCapped, &TrackerStats::track_capped},
    {Counter::kTrackTimeResets, &TrackerStats::time_resets},
};
}  // namespace

void Service::publish_status() {
  msg::DaemonStatus s;
  s.instance(cfg_.restart.instance);
  const double now = wall_now();
  s.time_unix_s(now);
  s.uptime_s(std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count());
  // the counters the engines keep themselves, summed over the radars
  std::uint64_t started = 0, dropped = 0, disagree = 0, out_of_gate = 0;
  std::array<std::uint64_t, kAssociationEndReasons> ended{};
  for (auto& [id, radar] : radars_) {
    started += radar->engine->associations_started();
    dropped += radar->engine->inbox_dropped();
    disagree += radar->engine->address_disagreements();
    out_of_gate += radar->engine->address_out_of_gate();
    for (int k = 1; k < kAssociationEndReasons; ++k)
      ended[static_cast<std::size_t>(k)] += radar->engine->associations_ended(static_cast<AssociationEndReason>(k));
  }
  counters_.set(Counter::kAssociationStarted, started);
  counters_.set(Counter::kAssociationAddressDisagreements, disagree);
  counters_.set(Counter::kAssociationAddressOutOfGate, out_of_gate);
  // the trackers' counts, summed over the radars
  std::array<std::uint64_t, std::size(kTrackerCounters)> tracker{};
  for (auto& [id, radar] : radars_) {
    const TrackerStats t = radar->engine->tracker_stats();
    for (std::size_t k = 0; k < std::size(kTrackerCounters); ++k) tracker[k] += t.*kTrackerCounters[k].second;
  }
  for (std::size_t k = 0; k < std::size(kTrackerCounters); ++k) counters_.set(kTrackerCounters[k].first, tracker[k]);
  counters_.set(Counter::kAssociationInboxDropped, dropped);
  for (int k = 1; k < kAssociationEndReasons; ++k)
    counters_.set(association_ended(static_cast<AssociationEndReason>(k)), ended[static_cast<std::size_t>(k)]);
  // ADS-B integrity: exclusion episodes by reason; the flights and pairs left out now
  std::array<std::uint64_t, kIntegrityReasons> excluded{};
  std::uint64_t excluded_flights = 0, excluded_pairs = 0;
  for (auto& [id, radar] : radars_) {
    for (int k = 1; k < kIntegrityReasons; ++k)
      excluded[static_cast<std::size_t>(k)] += radar->engine->integrity_excluded(static_cast<IntegrityReason>(k));
    excluded_flights += radar->engine->integrity_excluded_flights_now();
    excluded_pairs += radar->engine->integrity_excluded_pairs_now();
  }
  for (int k = 1; k < kIntegrityReasons; ++k)
    counters_.set(integrity_excluded(static_cast<IntegrityReason>(k)), excluded[static_cast<std::size_t>(k)]);
  counters_.set(Counter::kIntegrityExcludedFlights, excluded_flights);
  counters_.set(Counter::kIntegrityExcludedPairs, excluded_pairs);
  s.counters().reserve(kCounterCount);
  for (std::size_t i = 0; i < kCounterCount; ++i) {
    msg::Counter c;
    c.name(std::string(counter_name(static_cast<Counter>(i))));
    c.value(counters_.get(static_cast<Counter>(i)));
    s.counters().push_back(c);
  }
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
    ss.bias_stale(age > live_.load()->bias.max_age_s);
    ss.adsb_traffic(e.latest_adsb_time() > 0 && data_now - e.latest_adsb_time() < 60.0 && !b->associations.empty());
    ss.tracks(static_cast<std::uint32_t>(e.track_count()));
    ss.associated_tracks(static_cast<std::uint32_t>(b->associations.size()));
    double tmp = 0;
    for (const auto& [tn, v] : b->tmp) tmp += v;
    ss.mean_tmp(b->tmp.empty() ? 0.0 : tmp / static_cast<double>(b->tmp.size()));
    s.sensors().push_back(ss);
  }
  if (w_status_->write(&s)) counters_.add(Counter::kStatusPublished);
}

void Service::restore_state() {
  const RestartSettings& rs = cfg_.restart;
  if (rs.state_dir.empty()) return;
  const LoadedState st = load_state(rs.state_dir, rs.radars);
  for (const auto& p : st.problems) {
    log::warn(p);
    counters_.add(Counter::kStateIgnored);
  }
  for (const auto& [id, saved] : st.entries) {
    auto snap = std::make_shared<BiasSnapshot>();
    snap->estimate = saved.estimate;
    snap->noise = saved.noise;
    radars_.at(id)->engine->install(snap);
    counters_.add(Counter::kStateRestored);
    log::notice("radar " + std::to_string(id) + ": restored bias v" + std::to_string(saved.estimate.version) + " (" +
                saved.estimate.method + ") from " + state_file(rs.state_dir));
    const msg::BiasEstimate m = dds::to_msg(saved.estimate);
    if (w_bias_->write(const_cast<msg::BiasEstimate*>(&m))) counters_.add(Counter::kBiasPublished);
  }
}

void Service::save_state_now() {
  const std::string& dir = cfg_.restart.state_dir;
  if (dir.empty()) return;
  std::map<SensorId, SavedBias> entries;
  for (auto& [id, radar] : radars_) {
    const auto b = radar->engine->bias();
    if (b->estimate.version == 0) continue;
    entries[id] = SavedBias{b->estimate, b->noise, radar->engine->radar().site};
  }
  if (entries.empty()) return;
  std::lock_guard lk(state_mu_);
  try {
    save_state(dir, entries);
    counters_.add(Counter::kStateSaved);
  } catch (const std::exception& e) {
    counters_.add(Counter::kStateSaveErrors);
    log::err(std::string("cannot save state: ") + e.what());
  }
}

void Service::reload_config() {
  try {
    DaemonConfig n = load_config(cfg_.source_file);
    for (const auto& w : n.warnings) log::warn("SIGHUP: " + w);
    std::string restart_keys, live_keys;
    for (const auto& [key, apply] : changed_keys(cfg_, n)) {
      std::string& list = apply == Apply::kRestart ? restart_keys : live_keys;
      list += (list.empty() ? "" : ", ") + key;
    }
    if (!(n.restart == cfg_.restart)) {
      counters_.add(Counter::kConfigReloadErrors);
      log::warn("SIGHUP: " + cfg_.source_file + " changes keys that need a restart (" + restart_keys +
                "); nothing applied");
      return;
    }
    live_.store(std::make_shared<const LiveSettings>(n.live), std::memory_order_release);
    cfg_.live = n.live;
    counters_.add(Counter::kConfigReloads);
    log::notice("SIGHUP: reloaded " + cfg_.source_file + (live_keys.empty() ? " (no change)" : ": applied " + live_keys));
  } catch (const ConfigError& e) {
    counters_.add(Counter::kConfigReloadErrors);
    log::err(std::string("SIGHUP: configuration not reloaded: ") + e.what());
  }
}

bool Service::healthy() const {
  const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
  const double limit_s = std::max(5.0, 3.0 * live_.load()->bias.recompute_interval_s);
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
  log::notice(cfg_.restart.instance + ": running on DDS domain " + std::to_string(cfg_.restart.dds.domain_id) + " with " +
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
