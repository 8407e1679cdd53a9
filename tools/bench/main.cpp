// radreg-bench: end-to-end measurements of radreg on this machine, printed as one table.
//   dds        bare DDS round trip: RadarPlot ping-pong with a child `radreg-bench --pong` process
//   daemon     radregd in the loop: plot published -> its FilteredTrack received, at paced rates,
//              with ADS-B for a subset of the tracks so that association and the bias worker run
//   throughput the highest paced plot rate radregd keeps with nothing lost and no growing latency
//   memory     peak RSS of radregd with 4000 tracks over 10 radars and a full sliding window
//   lib        the lib/ micro-benchmarks (bench_* programs of the build directory)
// Everything runs over the loopback profile (config/fastdds-loopback.xml) on its own DDS domain,
// with one DDS participant in this process (the loopback profile's unicast discovery does not
// reliably discover peers from a second participant created later in the same process).
// Not a test: no assertions, no ctest. See README.md "Benchmarks".
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/child_process.hpp"
#include "dds/adapter.hpp"
#include "dds/node.hpp"
#include "geo/frames.hpp"
#include "radregPubSubTypes.h"


namespace {

using namespace radreg;
namespace fs = std::filesystem;
namespace fdds = radreg::dds::fdds;
namespace rdds = radreg::dds;
using Clock = std::chrono::steady_clock;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

constexpr const char* kTopicPing = "radreg/bench/Ping";
constexpr const char* kTopicPong = "radreg/bench/Pong";

double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
std::int64_t now_ns() { return Clock::now().time_since_epoch().count(); }
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// ------------------------------------------------------------------------------------------------
// options

struct Options {
  bool quick = false;
  std::string only;          ///< empty: every section
  std::string build_dir;     ///< where radregd and the bench_* programs are
  std::string profiles;      ///< Fast DDS profile (the loopback one)
  /// participant profile in that file, for this program and radregd; empty: the file's default
  std::string participant_profile;
  int domain = 207;
  int pingpong_n = 5000;
  double duration_s = 0;     ///< sustained-throughput duration per rate (0: 60 s, quick 10 s)
  bool keep = false;         ///< keep the temporary folder (configs, logs)
  // --pong (child) mode
  bool pong = false;
};

void usage() {
  std::cerr << "usage: radreg-bench [--quick] [--only dds|daemon|throughput|memory|lib] [--build-dir DIR]\n"
               "                    [--profiles XML] [--participant-profile NAME] [--domain N] [--pingpong N]\n"
               "                    [--duration S] [--keep]\n"
               "  --quick        shorter runs (throughput 10 s per rate, smaller memory window)\n"
               "  --only S       one section (daemon also runs dds, for the ratio)\n"
               "  --build-dir    the build tree (default: the one this program is in)\n"
               "  --profiles     Fast DDS profile (default: <source>/config/fastdds-loopback.xml)\n"
               "  --participant-profile  its participant profile, for radreg-bench and radregd (default:\n"
               "                 the file's is_default_profile)\n"
               "  --domain       DDS domain (default 207)\n"
               "  --pingpong     round trips of the bare DDS ping-pong (default 5000)\n"
               "  --duration     seconds per rate of the sustained-throughput section (default 60)\n"
               "  --keep         keep the temporary folder with configs and radregd logs\n";
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--quick") o.quick = true;
    else if (a == "--only") o.only = next();
    else if (a == "--build-dir") o.build_dir = next();
    else if (a == "--profiles") o.profiles = next();
    else if (a == "--participant-profile") o.participant_profile = next();
    else if (a == "--domain") o.domain = std::stoi(next());
    else if (a == "--pingpong") o.pingpong_n = std::stoi(next());
    else if (a == "--duration") o.duration_s = std::stod(next());
    else if (a == "--keep") o.keep = true;
    else if (a == "--pong") o.pong = true;
    else if (a == "--help" || a == "-h") { usage(); std::exit(0); }
    else return false;
  }
  static const std::vector<std::string> sections{"", "dds", "daemon", "throughput", "memory", "lib"};
  if (std::find(sections.begin(), sections.end(), o.only) == sections.end()) return false;
  return o.domain >= 0 && o.domain <= 232 && o.pingpong_n > 0 && o.duration_s >= 0;
}

// ------------------------------------------------------------------------------------------------
// child processes

std::atomic<bool> g_problem{false};  ///< something failed: keep the temporary folder
std::mutex g_children_mu;
std::vector<pid_t> g_children;  ///< killed on SIGINT/SIGTERM of the bench

/// A child process of the bench, killed with it on SIGINT/SIGTERM.
class Child : public ChildProcess {
 public:
  Child(const std::vector<std::string>& argv, const std::string& log_path) : ChildProcess(argv, log_path) {
    if (pid() > 0) {
      std::lock_guard lk(g_children_mu);
      g_children.push_back(pid());
    }
  }
  ~Child() {
    std::lock_guard lk(g_children_mu);
    g_children.erase(std::remove(g_children.begin(), g_children.end(), pid()), g_children.end());
  }
  bool stop(std::chrono::milliseconds timeout = std::chrono::seconds(20)) { return ChildProcess::stop(timeout); }
};

void on_fatal_signal(int sig) {
  // async-signal-safe: kill the children we started (by pid), then die
  for (pid_t p : g_children) kill(p, SIGKILL);
  signal(sig, SIG_DFL);
  raise(sig);
}

struct ProcMem {
  double hwm_mb = 0, rss_mb = 0;
};
ProcMem proc_mem(pid_t pid) {
  ProcMem m;
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    auto kb = [&](const char* key) { return std::stod(line.substr(std::strlen(key))) / 1024.0; };
    if (line.rfind("VmHWM:", 0) == 0) m.hwm_mb = kb("VmHWM:");
    if (line.rfind("VmRSS:", 0) == 0) m.rss_mb = kb("VmRSS:");
  }
  return m;
}

// ------------------------------------------------------------------------------------------------
// statistics

struct Quantiles {
  std::size_t n = 0;
  double p50 = NAN, p99 = NAN, max = NAN;
};
Quantiles quantiles(std::vector<double> v) {
  Quantiles q;
  q.n = v.size();
  if (v.empty()) return q;
  std::sort(v.begin(), v.end());
  auto at = [&](double p) { return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))]; };
  q.p50 = at(0.5);
  q.p99 = at(0.99);
  q.max = v.back();
  return q;
}

std::string us(double x) {
  if (!std::isfinite(x)) return "-";
  std::ostringstream s;
  if (x >= 100000) s << std::fixed << std::setprecision(0) << x / 1000.0 << " ms";
  else if (x >= 10000) s << std::fixed << std::setprecision(1) << x / 1000.0 << " ms";
  else s << std::fixed << std::setprecision(0) << x << " us";
  return s.str();
}
std::string fmt(double x, int prec = 1) {
  if (!std::isfinite(x)) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(prec) << x;
  return s.str();
}
std::string pad(const std::string& s, std::size_t w) { return s.size() >= w ? s + " " : s + std::string(w - s.size(), ' '); }
std::string rpad(const std::string& s, std::size_t w) { return s.size() >= w ? " " + s : std::string(w - s.size(), ' ') + s; }

// ------------------------------------------------------------------------------------------------
// synthetic traffic: straight lines through the coverage, ADS-B for a subset, plots = the ADS-B
// position converted to polar by the radar's RadarFrame, plus a polar bias and noise

struct TrafficConfig {
  std::vector<Geodetic> sites;   ///< radar i has sensor id i+1
  int tracks = 1000;             ///< simultaneous tracks (slots), over all radars (slot % radars)
  double scan_s = 4.0;           ///< each track has one plot per scan
  int adsb_every = 10;           ///< every n-th slot also broadcasts ADS-B
  double adsb_period_s = 2.0;
  double lifetime_s = 1200.0;    ///< a slot's straight line lasts this long (then a new track)
  double no_end_s = 0.0;         ///< no straight line ends in the first no_end_s of data time
  Time t0 = 1.7e9;
  std::uint64_t seed = 1;
};

class Traffic {
 public:
  explicit Traffic(TrafficConfig c) : c_(std::move(c)), rng_(c_.seed) {
    for (const auto& s : c_.sites) frames_.emplace_back(s);
    slots_.resize(static_cast<std::size_t>(c_.tracks));
    for (std::size_t i = 0; i < slots_.size(); ++i) slots_[i].off = (c_.lifetime_s - c_.no_end_s) * frac(0.6180339887 * static_cast<double>(i + 1));
    // every adsb_every-th track of each radar (slot s is radar s % radars' track s / radars)
    const int radars = static_cast<int>(c_.sites.size());
    for (int s = 0; s < c_.tracks; ++s)
      if ((s / radars) % c_.adsb_every == 0) adsb_slots_.push_back(s);
    n_adsb_ = static_cast<int>(adsb_slots_.size());
  }
  const TrafficConfig& config() const { return c_; }
  int adsb_aircraft() const { return n_adsb_; }
  /// plots per second of data time, ADS-B reports per second of data time
  double plot_data_rate() const { return c_.tracks / c_.scan_s; }
  double adsb_data_rate() const { return n_adsb_ / c_.adsb_period_s; }

  Time plot_time(std::uint64_t j) const { return c_.t0 + static_cast<double>(j) * c_.scan_s / c_.tracks; }
  Time adsb_time(std::uint64_t m) const { return c_.t0 + 0.37 + static_cast<double>(m) * c_.adsb_period_s / n_adsb_; }
  int slot_of_plot(std::uint64_t j) const { return static_cast<int>(j % static_cast<std::uint64_t>(c_.tracks)); }
  int slot_of_track(TrackNumber tn) const { return static_cast<int>((tn - 1) % static_cast<TrackNumber>(c_.tracks)); }

  RadarPlot plot(std::uint64_t j) {
    const int s = slot_of_plot(j);
    const Time t = plot_time(j);
    Slot& sl = at(s, t);
    const RadarFrame& f = frames_[static_cast<std::size_t>(s) % frames_.size()];
    const Geodetic g = f.enu_to_geodetic(sl.p0 + sl.v * (t - sl.tc));
    Polar z = f.geodetic_to_polar(g);
    z.range_m = z.range_m * (1.0 + 2e-4) + 120.0 + 40.0 * n_(rng_);
    z.azimuth_deg = wrap_360(z.azimuth_deg + 0.12 + 0.06 * n_(rng_));
    z.elevation_deg = z.elevation_deg + 0.08 + 0.10 * n_(rng_);
    RadarPlot p;
    p.sensor = static_cast<SensorId>(static_cast<std::size_t>(s) % frames_.size() + 1);
    p.has_track_number = true;
    p.track_number = track_number(s, sl.gen);
    p.time = t;
    p.polar = z;
    p.has_mode_c = true;
    p.mode_c_height_m = std::round((g.height_m - 60.0) / 30.48) * 30.48;
    p.has_mode_3a = true;
    p.mode_3a = static_cast<std::uint16_t>(s % 4096);
    return p;
  }

  AdsbReport adsb(std::uint64_t m) {
    const int a = static_cast<int>(m % static_cast<std::uint64_t>(n_adsb_));
    const int s = adsb_slots_[static_cast<std::size_t>(a)];
    const Time t = adsb_time(m);
    Slot& sl = at(s, t);
    const RadarFrame& f = frames_[static_cast<std::size_t>(s) % frames_.size()];
    AdsbReport r;
    r.icao24 = 0x800000u | ((static_cast<std::uint32_t>(sl.gen) & 0x7FFu) << 12) | static_cast<std::uint32_t>(s);
    r.callsign = "BNC" + std::to_string(s);
    r.time = t;
    r.position = f.enu_to_geodetic(sl.p0 + sl.v * (t - sl.tc));
    r.baro_height_m = r.position.height_m - 60.0;
    r.vel_east_mps = sl.v.x();
    r.vel_north_mps = sl.v.y();
    r.vel_up_mps = 0.0;
    r.nacp = 9;
    r.nic = 8;
    return r;
  }

 private:
  struct Slot {
    std::int64_t gen = -1;
    double off = 0;  ///< phase of the slot's life cycle, [0, lifetime)
    Vec3 p0;         ///< ENU position at the closest approach, metres
    Vec3 v;          ///< ENU velocity, m/s
    double tc = 0;   ///< time of the closest approach
  };
  static double frac(double x) { return x - std::floor(x); }
  TrackNumber track_number(int s, std::int64_t gen) const {
    return static_cast<TrackNumber>(1 + s + static_cast<std::int64_t>(c_.tracks) * gen);
  }
  Slot& at(int s, Time t) {
    Slot& sl = slots_[static_cast<std::size_t>(s)];
    const auto gen = static_cast<std::int64_t>(std::floor((t - c_.t0 + sl.off) / c_.lifetime_s));
    if (gen != sl.gen) {
      sl.gen = gen;
      std::mt19937_64 r(c_.seed * 0x9E3779B97F4A7C15ULL ^ (static_cast<std::uint64_t>(s) << 20) ^ static_cast<std::uint64_t>(gen));
      std::uniform_real_distribution<double> u(0.0, 1.0);
      const double heading = 2 * std::numbers::pi * u(r);
      const double speed = 140.0 + 100.0 * u(r);
      const double cpa = (u(r) < 0.5 ? -1.0 : 1.0) * (10e3 + 50e3 * u(r));
      const double alt = 5000.0 + 6000.0 * u(r);
      const Vec3 dir(std::sin(heading), std::cos(heading), 0.0), side(std::cos(heading), -std::sin(heading), 0.0);
      sl.p0 = cpa * side + Vec3(0, 0, alt);
      sl.v = speed * dir;
      sl.tc = c_.t0 - sl.off + (static_cast<double>(gen) + 0.5) * c_.lifetime_s;
    }
    return sl;
  }

  TrafficConfig c_;
  std::vector<RadarFrame> frames_;
  std::vector<Slot> slots_;
  std::vector<int> adsb_slots_;
  int n_adsb_ = 1;
  std::mt19937_64 rng_;
  std::normal_distribution<double> n_{0.0, 1.0};
};

// ------------------------------------------------------------------------------------------------
// plot -> FilteredTrack matching (by track number and time)

class Matcher {
 public:
  static constexpr std::size_t kRing = 64;
  void reset(const Traffic* traffic) {
    std::lock_guard lk(mu_);
    traffic_ = traffic;
    rings_.assign(static_cast<std::size_t>(traffic->config().tracks), {});
    heads_.assign(rings_.size(), 0);
    lat_us_.clear();
    in_us_.clear();
    matched_ = unmatched_ = 0;
  }
  /// Before the write: registers plot `seq` (its index in the vectors returned by latencies()).
  std::size_t sent(const RadarPlot& p) {
    std::lock_guard lk(mu_);
    const auto s = static_cast<std::size_t>(traffic_->slot_of_track(p.track_number));
    const std::size_t seq = lat_us_.size();
    lat_us_.push_back(NAN);
    in_us_.push_back(NAN);
    rings_[s][heads_[s]] = Sent{p.track_number, p.time, now_ns(), wall_now(), seq, false};
    heads_[s] = (heads_[s] + 1) % kRing;
    return seq;
  }
  /// Stops matching (the traffic generator goes away); late samples are ignored.
  void detach() {
    std::lock_guard lk(mu_);
    traffic_ = nullptr;
  }
  void received(const msg::FilteredTrack& m, std::int64_t recv_ns) {
    std::lock_guard lk(mu_);
    if (!traffic_) return;
    const auto s = static_cast<std::size_t>(traffic_->slot_of_track(m.track_number()));
    if (s >= rings_.size()) return;
    Sent* best = nullptr;
    for (auto& e : rings_[s]) {
      if (e.matched || e.tn != m.track_number() || std::abs(e.time - m.time_unix_s()) > 1.0) continue;
      if (!best || std::abs(e.time - m.time_unix_s()) < std::abs(best->time - m.time_unix_s())) best = &e;
    }
    if (!best) {
      ++unmatched_;
      return;
    }
    best->matched = true;
    lat_us_[best->seq] = static_cast<float>(static_cast<double>(recv_ns - best->send_ns) / 1e3);
    in_us_[best->seq] = static_cast<float>((m.plot_received_unix_s() - best->send_wall) * 1e6);
    ++matched_;
  }
  std::size_t matched() {
    std::lock_guard lk(mu_);
    return matched_;
  }
  std::size_t unmatched() {
    std::lock_guard lk(mu_);
    return unmatched_;
  }
  /// Latencies (us, NaN = not received) of plots [from, to): total, and the publish -> radregd leg.
  void latencies(std::size_t from, std::size_t to, std::vector<float>& total, std::vector<float>& in) {
    std::lock_guard lk(mu_);
    to = std::min(to, lat_us_.size());
    total.assign(lat_us_.begin() + static_cast<std::ptrdiff_t>(from), lat_us_.begin() + static_cast<std::ptrdiff_t>(to));
    in.assign(in_us_.begin() + static_cast<std::ptrdiff_t>(from), in_us_.begin() + static_cast<std::ptrdiff_t>(to));
  }
  std::size_t size() {
    std::lock_guard lk(mu_);
    return lat_us_.size();
  }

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

// ------------------------------------------------------------------------------------------------
// the one DDS participant of this process

template <class Msg, class Fn>
class Listener : public fdds::DataReaderListener {
 public:
  explicit Listener(Fn fn) : fn_(std::move(fn)) {}
  void on_data_available(fdds::DataReader* r) override {
    fdds::SampleInfo info;
    while (r->take_next_sample(&msg_, &info) == ReturnCode::RETCODE_OK)
      if (info.valid_data) fn_(msg_);
  }

 private:
  Fn fn_;
  Msg msg_;
};
template <class Msg, class Fn>
std::unique_ptr<fdds::DataReaderListener> listener(Fn fn) {
  return std::make_unique<Listener<Msg, Fn>>(std::move(fn));
}

struct BiasSeen {
  std::uint32_t version = 0, points = 0, tracks = 0;
  double from = 0, to = 0, before = 0, after = 0;
  std::string method;
};

class Bench {
 public:
  Bench(int domain, const std::string& profiles, const std::string& participant_profile) {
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
    l_track_ = listener<msg::FilteredTrack>([this](const msg::FilteredTrack& m) { matcher.received(m, now_ns()); });
    l_status_ = listener<msg::DaemonStatus>([this](const msg::DaemonStatus& m) { on_status(m); });
    l_bias_ = listener<msg::BiasEstimate>([this](const msg::BiasEstimate& m) { on_bias(m); });
    l_pong_ = listener<msg::RadarPlot>([this](const msg::RadarPlot& m) {
      const std::int64_t t = now_ns();
      {
        std::lock_guard lk(pong_mu_);
        pong_seq_ = m.track_number();
        pong_ns_ = t;
      }
      pong_cv_.notify_one();
    });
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
      r_track_ = sub_ ? sub_->create_datareader(tt, q, l_track_.get(), fdds::StatusMask::data_available()) : nullptr;
      if (!r_track_) throw rdds::DdsError("cannot create the FilteredTrack reader");
    }
    r_status_ = node_->reader(ts, rdds::Stream::kState, l_status_.get());
    node_->reader(tb, rdds::Stream::kState, l_bias_.get());
    // the ping goes as a plot into radregd (reliable), the pong comes back as a FilteredTrack
    // (best-effort): the bare round trip has radregd's QoS on both hops
    r_pong_ = node_->reader(tpong, rdds::Stream::kTracks, l_pong_.get(), 5000);
  }
  ~Bench() { node_.reset(); }

  Matcher matcher;

  // --- radregd
  void expect_instance(const std::string& name) {
    std::lock_guard lk(mu_);
    instance_ = name;
    status_.reset();
    statuses_.clear();
    biases_.clear();
    bias_count_ = 0;
  }
  /// Waits until radregd `instance_` is matched on every topic and has published a status.
  bool wait_daemon(std::chrono::milliseconds t) {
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
  /// Waits until no radregd is matched any more (after one stopped).
  void wait_no_daemon(std::chrono::milliseconds t) {
    const auto end = Clock::now() + t;
    while (Clock::now() < end) {
      fdds::PublicationMatchedStatus a;
      w_plot_->get_publication_matched_status(a);
      if (a.current_count == 0) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  std::optional<msg::DaemonStatus> status() {
    std::lock_guard lk(mu_);
    return status_;
  }
  std::uint64_t counter(const std::string& name) {
    std::lock_guard lk(mu_);
    if (!status_) return 0;
    for (const auto& c : status_->counters())
      if (c.name().to_string() == name) return c.value();
    return 0;
  }
  /// The daemon's own hot-path latency (per status period) since the last call.
  std::vector<std::array<double, 3>> take_daemon_latency() {
    std::lock_guard lk(mu_);
    std::vector<std::array<double, 3>> v;
    v.swap(statuses_);
    return v;
  }
  std::map<SensorId, BiasSeen> biases(std::size_t* count = nullptr) {
    std::lock_guard lk(mu_);
    if (count) *count = bias_count_;
    return biases_;
  }
  /// Waits until the status shows `name` >= v (or the timeout passes).
  bool wait_counter(const std::string& name, std::uint64_t v, std::chrono::milliseconds t) {
    const auto end = Clock::now() + t;
    while (Clock::now() < end) {
      if (counter(name) >= v) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return counter(name) >= v;
  }

  // --- publishing
  void publish(const RadarPlot& p) {
    msg::RadarPlot m = rdds::to_msg(p);
    w_plot_->write(&m);
  }
  void publish(const AdsbReport& a) {
    msg::AdsbReport m = rdds::to_msg(a);
    w_adsb_->write(&m);
  }

  // --- ping-pong
  bool wait_pong_peer(std::chrono::milliseconds t) {
    return rdds::Node::wait_matched(w_ping_, 1, t) && rdds::Node::wait_matched(r_pong_, 1, t);
  }
  /// One round trip; microseconds, or NaN after a 1-s timeout.
  double ping(std::uint32_t seq, const msg::RadarPlot& proto) {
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

 private:
  void on_status(const msg::DaemonStatus& m) {
    std::lock_guard lk(mu_);
    if (m.instance().to_string() != instance_) return;
    status_ = m;
    if (m.latency_max_us() > 0) statuses_.push_back({m.latency_p50_us(), m.latency_p99_us(), m.latency_max_us()});
  }
  void on_bias(const msg::BiasEstimate& m) {
    std::lock_guard lk(mu_);
    ++bias_count_;
    BiasSeen& b = biases_[m.sensor_id()];
    b.version = m.version();
    b.points = m.points_used();
    b.tracks = m.tracks_used();
    b.from = m.valid_from_unix_s();
    b.to = m.valid_to_unix_s();
    b.before = m.residual_before_m();
    b.after = m.residual_after_m();
    b.method = m.method().to_string();
  }

  std::unique_ptr<rdds::Node> node_;
  fdds::Subscriber* sub_ = nullptr;
  fdds::DataWriter* w_plot_ = nullptr;
  fdds::DataWriter* w_adsb_ = nullptr;
  fdds::DataWriter* w_ping_ = nullptr;
  fdds::DataReader* r_track_ = nullptr;
  fdds::DataReader* r_status_ = nullptr;
  fdds::DataReader* r_pong_ = nullptr;
  std::unique_ptr<fdds::DataReaderListener> l_track_, l_status_, l_bias_, l_pong_;

  std::mutex mu_;
  std::string instance_;
  std::optional<msg::DaemonStatus> status_;
  std::vector<std::array<double, 3>> statuses_;
  std::map<SensorId, BiasSeen> biases_;
  std::size_t bias_count_ = 0;

  std::mutex pong_mu_;
  std::condition_variable pong_cv_;
  std::uint32_t pong_seq_ = ~0u;
  std::int64_t pong_ns_ = 0;
};

// ------------------------------------------------------------------------------------------------
// --pong: the child of the ping-pong, echoes every Ping as a Pong from the DDS listener thread
// (as radregd answers a plot from its listener thread)

int run_pong(const Options& o) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  rdds::NodeOptions no;
  no.domain_id = o.domain;
  no.profiles_file = o.profiles;
  no.participant_profile = o.participant_profile;
  no.name = "radreg-bench-pong";
  rdds::Node node(no);
  using fdds::TypeSupport;
  auto* tping = node.topic(kTopicPing, TypeSupport(new msg::RadarPlotPubSubType()));
  auto* tpong = node.topic(kTopicPong, TypeSupport(new msg::RadarPlotPubSubType()));
  fdds::DataWriter* w = node.writer(tpong, rdds::Stream::kTracks, 1);
  auto l = listener<msg::RadarPlot>([w](const msg::RadarPlot& m) { w->write(const_cast<msg::RadarPlot*>(&m)); });
  node.reader(tping, rdds::Stream::kSamples, l.get(), 5000);
  int sig = 0;
  sigwait(&set, &sig);
  return 0;
}

// ------------------------------------------------------------------------------------------------
// the sections

struct Env {
  Options opt;
  std::string radregd;
  fs::path tmp;
  int daemon_runs = 0;
};

std::string radar_json(int id, const Geodetic& g) {
  std::ostringstream s;
  s << std::setprecision(10) << "{ \"id\": " << id << ", \"name\": \"bench-" << id << "\", \"site\": { \"lat_deg\": " << g.lat_deg
    << ", \"lon_deg\": " << g.lon_deg << ", \"height_m\": " << g.height_m << " }, \"scan_period_s\": 4.0 }";
  return s.str();
}

/// A radregd on its own config (time reference "data", loopback profile, the bench's domain).
class Daemon {
 public:
  Daemon(Env& env, Bench& bench, const std::vector<Geodetic>& sites, const std::string& extra_bias = "") {
    ++env.daemon_runs;
    instance_ = "bench-" + std::to_string(getpid()) + "-" + std::to_string(env.daemon_runs);
    const fs::path cfg = env.tmp / (instance_ + ".json");
    {
      std::ofstream f(cfg);
      f << "{ \"instance\": \"" << instance_ << "\", \"dds\": { \"domain_id\": " << env.opt.domain
        << ", \"profiles_file\": \"" << env.opt.profiles << "\"";
      if (!env.opt.participant_profile.empty()) f << ", \"participant_profile\": \"" << env.opt.participant_profile << "\"";
      f << " }, \"radars\": [";
      for (std::size_t i = 0; i < sites.size(); ++i) f << (i ? ", " : "") << radar_json(static_cast<int>(i + 1), sites[i]);
      f << "], \"input\": { \"time_reference\": \"data\" }";
      if (!extra_bias.empty()) f << ", \"bias\": { " << extra_bias << " }";
      f << ", \"status_period_s\": 0.25, \"state_dir\": \"\" }\n";
    }
    log_ = (env.tmp / (instance_ + ".log")).string();
    bench.expect_instance(instance_);
    child_ = std::make_unique<Child>(std::vector<std::string>{env.radregd, "--config", cfg.string()}, log_);
    if (child_->pid() <= 0) throw std::runtime_error("cannot start " + env.radregd);
    if (!bench.wait_daemon(std::chrono::seconds(20)))
      throw std::runtime_error("radregd did not come up on DDS within 20 s (log: " + log_ + ")");
    bench_ = &bench;
  }
  ~Daemon() { stop(); }
  pid_t pid() const { return child_->pid(); }
  bool running() { return child_->running(); }
  void stop() {
    if (!child_) return;
    const auto t0 = Clock::now();
    if (!child_->stop()) {
      std::cout << "  (radregd did not stop within 20 s of SIGTERM: killed; log " << log_ << ")\n";
      g_problem = true;
    } else if (seconds_since(t0) > 2.0) {
      std::cout << "  (radregd took " << fmt(seconds_since(t0), 1) << " s to stop after SIGTERM)\n";
    }
    child_.reset();
    bench_->wait_no_daemon(std::chrono::seconds(5));
  }
  const std::string& log() const { return log_; }

 private:
  std::string instance_, log_;
  std::unique_ptr<Child> child_;
  Bench* bench_ = nullptr;
};

/// Publishes plots [j0, j0+n) paced at `rate` plots/s (wall), with the ADS-B reports whose data
/// time falls before each plot; `m` is the next ADS-B index (continued across calls).
struct StreamResult {
  std::size_t seq_from = 0, seq_to = 0;
  std::uint64_t plots = 0, adsb = 0;
  double seconds = 0;
  double achieved = 0;  ///< plots per second actually written
};
StreamResult stream(Bench& b, Traffic& tr, std::uint64_t j0, std::uint64_t n, double rate, std::uint64_t& m) {
  StreamResult r;
  r.seq_from = b.matcher.size();
  const auto start = Clock::now() + std::chrono::milliseconds(20);
  const double dt = 1.0 / rate;
  auto due = [&](std::uint64_t k) {
    return start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(static_cast<double>(k) * dt));
  };
  // wake at most every 200 us at high rates (the plots then go out in small bursts, as a radar's do)
  const auto quantum = std::chrono::microseconds(rate > 4000 ? 200 : 0);
  auto last_wake = Clock::now();
  Clock::time_point first{}, last{};
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto d = due(k);
    auto now = Clock::now();
    if (now < d) {
      std::this_thread::sleep_until(std::max(d, last_wake + quantum));
      last_wake = Clock::now();
    }
    const std::uint64_t j = j0 + k;
    const Time t = tr.plot_time(j);
    while (tr.adsb_time(m) <= t) {
      b.publish(tr.adsb(m++));
      ++r.adsb;
    }
    const RadarPlot p = tr.plot(j);
    b.matcher.sent(p);
    b.publish(p);
    if (k == 0) first = Clock::now();
    ++r.plots;
  }
  last = Clock::now();
  r.seq_to = b.matcher.size();
  r.seconds = std::chrono::duration<double>(last - first).count();
  r.achieved = r.plots > 1 && r.seconds > 0 ? static_cast<double>(r.plots - 1) / r.seconds : rate;
  return r;
}

/// Waits until every plot published so far has its FilteredTrack (or nothing arrives for 3 s).
void drain(Bench& b, std::chrono::seconds max = std::chrono::seconds(60)) {
  const auto end = Clock::now() + max;
  std::size_t last = b.matcher.matched();
  auto last_change = Clock::now();
  while (Clock::now() < end && b.matcher.matched() < b.matcher.size()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::size_t now = b.matcher.matched();
    if (now != last) {
      last = now;
      last_change = Clock::now();
    } else if (Clock::now() - last_change > std::chrono::seconds(3)) {
      break;
    }
  }
}

struct LatencyFigures {
  Quantiles total, in;
  std::size_t lost = 0;
  double first_p50 = NAN, last_p50 = NAN;  ///< p50 of the first and last 10 % (by publish order)
};
LatencyFigures figures(Bench& b, const StreamResult& s) {
  std::vector<float> tot, in;
  b.matcher.latencies(s.seq_from, s.seq_to, tot, in);
  LatencyFigures f;
  std::vector<double> t, i, first, last;
  const std::size_t tenth = tot.size() / 10;
  for (std::size_t k = 0; k < tot.size(); ++k) {
    if (!std::isfinite(tot[k])) {
      ++f.lost;
      continue;
    }
    t.push_back(tot[k]);
    i.push_back(in[k]);
    if (k < tenth) first.push_back(tot[k]);
    if (k >= tot.size() - tenth) last.push_back(tot[k]);
  }
  f.total = quantiles(t);
  f.in = quantiles(i);
  f.first_p50 = quantiles(first).p50;
  f.last_p50 = quantiles(last).p50;
  return f;
}

// --- machine

void print_machine() {
  std::string model = "?";
  {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("model name", 0) == 0) {
        model = line.substr(line.find(':') + 2);
        break;
      }
  }
  double mem_gb = 0;
  {
    std::ifstream in("/proc/meminfo");
    std::string k;
    double v;
    if (in >> k >> v) mem_gb = v / 1024.0 / 1024.0;
  }
  std::string load = "?";
  {
    std::ifstream in("/proc/loadavg");
    std::getline(in, load);
    load = load.substr(0, load.find(' ', load.find(' ', load.find(' ') + 1) + 1));
  }
  std::string kernel;
  {
    std::ifstream in("/proc/sys/kernel/osrelease");
    std::getline(in, kernel);
  }
  std::cout << "machine: " << std::thread::hardware_concurrency() << " CPUs (nproc " << sysconf(_SC_NPROCESSORS_ONLN)
            << "), " << model << ", " << fmt(mem_gb, 1) << " GiB RAM, Linux " << kernel << ", load average " << load
            << "\n";
}

// --- dds

/// The plot rates of the daemon-in-the-loop section; the bare round trip is also measured paced
/// at each rate below kBackToBackRate (an idle core between samples wakes up slower than a busy
/// one, on both sides of the loop), back to back above it.
const std::vector<double> kDaemonRates{500, 2000, 20000};
constexpr double kBackToBackRate = 5000;

struct DdsFigures {
  Quantiles q;                      ///< back to back
  std::map<double, Quantiles> paced;  ///< one ping per 1/rate s
  std::size_t timeouts = 0;
  /// The limit for a daemon run at `rate`.
  const Quantiles& at(double rate) const {
    const auto it = paced.find(rate);
    return it == paced.end() ? q : it->second;
  }
};

std::optional<DdsFigures> section_dds(Env& env, Bench& b) {
  std::cout << "\n== bare DDS round trip: RadarPlot ping-pong with a child process (radregd's QoS and profile; "
            << "no data-sharing)\n";
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  Child pong({self, "--pong", "--domain", std::to_string(env.opt.domain), "--profiles", env.opt.profiles,
              "--participant-profile", env.opt.participant_profile},
             (env.tmp / "pong.log").string());
  if (!b.wait_pong_peer(std::chrono::seconds(15))) {
    std::cout << "  the pong process did not match within 15 s (log " << (env.tmp / "pong.log").string() << ")\n";
    return std::nullopt;
  }
  RadarPlot p;
  p.sensor = 1;
  p.has_track_number = true;
  p.time = wall_now();
  p.polar = {85000.0, 123.4, 2.5};
  p.has_mode_c = true;
  p.mode_c_height_m = 9000;
  const msg::RadarPlot proto = rdds::to_msg(p);
  DdsFigures f;
  for (int i = 0; i < 300; ++i) b.ping(static_cast<std::uint32_t>(i), proto);  // warm-up
  std::vector<double> rt;
  rt.reserve(static_cast<std::size_t>(env.opt.pingpong_n));
  for (int i = 0; i < env.opt.pingpong_n; ++i) {
    const double x = b.ping(static_cast<std::uint32_t>(1000000 + i), proto);
    if (std::isfinite(x)) rt.push_back(x);
    else ++f.timeouts;
  }
  f.q = quantiles(rt);
  std::cout << "  " << pad("pings/s", 14) << pad("round trips", 14) << rpad("p50", 10) << rpad("p99", 10) << rpad("max", 10)
            << "   timeouts\n";
  auto row = [&](const std::string& label, const Quantiles& q, std::size_t timeouts) {
    std::cout << "  " << pad(label, 14) << pad(std::to_string(q.n), 14) << rpad(us(q.p50), 10) << rpad(us(q.p99), 10)
              << rpad(us(q.max), 10) << "   " << timeouts << "\n";
  };
  row("back to back", f.q, f.timeouts);
  std::uint32_t seq = 2000000;
  for (double rate : kDaemonRates) {
    if (rate >= kBackToBackRate) continue;
    const int n = std::min(env.opt.pingpong_n, env.opt.quick ? 1000 : 2000);
    std::vector<double> v;
    std::size_t timeouts = 0;
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
    auto next = Clock::now();
    for (int i = 0; i < n; ++i) {
      std::this_thread::sleep_until(next += period);
      const double x = b.ping(seq++, proto);
      if (std::isfinite(x)) v.push_back(x);
      else ++timeouts;
    }
    f.paced[rate] = quantiles(v);
    row(fmt(rate, 0), f.paced[rate], timeouts);
  }
  pong.stop();
  return f;
}

// --- daemon in the loop

TrafficConfig single_radar_traffic() {
  TrafficConfig c;
  c.sites = {Geodetic{47.4820, 8.3970, 866.0}};
  c.tracks = 1000;
  c.adsb_every = 10;
  c.adsb_period_s = 2.0;
  c.seed = 7;
  return c;
}

void section_daemon(Env& env, Bench& b, const std::optional<DdsFigures>& dds_fig) {
  const double phase_s = env.opt.quick ? 4.0 : 10.0;
  Traffic tr(single_radar_traffic());
  std::cout << "\n== radregd in the loop: plot published -> its FilteredTrack received (1 radar, " << tr.config().tracks
            << " tracks, ADS-B for " << tr.adsb_aircraft() << " of them every " << tr.config().adsb_period_s
            << " s; " << fmt(phase_s, 0) << " s per rate)\n";
  b.matcher.reset(&tr);
  Daemon d(env, b, tr.config().sites);
  std::uint64_t j = 0, m = 0;
  // warm-up: two scans of every track at 2000 plots/s (track initiation, first associations)
  {
    const auto w = stream(b, tr, j, 2 * static_cast<std::uint64_t>(tr.config().tracks), 2000.0, m);
    j += w.plots;
    drain(b, std::chrono::seconds(10));
  }
  std::cout << "  " << pad("plots/s", 9) << rpad("ADS-B/s", 8) << rpad("p50", 9) << rpad("p99", 9) << rpad("max", 9)
            << rpad("p50/DDS", 9) << rpad("p99/DDS", 9) << rpad("in p50", 9) << rpad("hot p50", 9) << rpad("hot p99", 9)
            << rpad("lost", 6) << rpad("attempts", 10) << rpad("biases", 8) << rpad("assoc", 7) << "\n";
  for (double rate : kDaemonRates) {
    const std::uint64_t attempts0 = b.counter("bias.attempts");
    std::size_t nb0 = 0;
    b.biases(&nb0);
    b.take_daemon_latency();
    const auto n = static_cast<std::uint64_t>(rate * phase_s);
    const StreamResult s = stream(b, tr, j, n, rate, m);
    j += s.plots;
    drain(b, std::chrono::seconds(30));
    std::this_thread::sleep_for(std::chrono::milliseconds(600));  // a status or two after the phase
    const LatencyFigures f = figures(b, s);
    const auto hot = b.take_daemon_latency();
    std::vector<double> h50, h99;
    for (const auto& h : hot) {
      h50.push_back(h[0]);
      h99.push_back(h[1]);
    }
    std::size_t nb = 0;
    b.biases(&nb);
    const auto st = b.status();
    std::uint32_t assoc = 0;
    if (st)
      for (const auto& ss : st->sensors()) assoc += ss.associated_tracks();
    const double r50 = dds_fig ? f.total.p50 / dds_fig->at(rate).p50 : NAN;
    const double r99 = dds_fig ? f.total.p99 / dds_fig->at(rate).p99 : NAN;
    std::cout << "  " << pad(fmt(s.achieved, 0), 9) << rpad(fmt(static_cast<double>(s.adsb) / s.seconds, 0), 8)
              << rpad(us(f.total.p50), 9) << rpad(us(f.total.p99), 9) << rpad(us(f.total.max), 9) << rpad(fmt(r50, 1) + "x", 9)
              << rpad(fmt(r99, 1) + "x", 9) << rpad(us(f.in.p50), 9) << rpad(us(quantiles(h50).p50), 9)
              << rpad(us(quantiles(h99).max), 9) << rpad(std::to_string(f.lost), 6)
              << rpad("+" + std::to_string(b.counter("bias.attempts") - attempts0), 10) << rpad("+" + std::to_string(nb - nb0), 8)
              << rpad(std::to_string(assoc), 7) << "\n";
  }
  const std::uint64_t published = b.matcher.size();
  std::cout << "  radregd counters: plot.received " << b.counter("plot.received") << " of " << published
            << " published, plot.accepted " << b.counter("plot.accepted") << ", adsb.received " << b.counter("adsb.received")
            << " of " << m << ", track.published " << b.counter("track.published") << ", bias.attempts "
            << b.counter("bias.attempts") << ", bias.published " << b.counter("bias.published") << "\n";
  for (const auto& [id, bs] : b.biases())
    std::cout << "  last BiasEstimate of radar " << id << ": v" << bs.version << " " << bs.method << ", " << bs.points
              << " pairs from " << bs.tracks << " tracks, residual " << fmt(bs.before, 0) << " -> " << fmt(bs.after, 0)
              << " m\n";
  std::cout << "  (p50/DDS, p99/DDS: against the bare round trip paced at the same rate, back to back from "
            << fmt(kBackToBackRate, 0) << "/s; in p50: publish -> radregd's listener, from "
               "FilteredTrack.plot_received_unix_s; hot p50/p99: radregd's own DaemonStatus latency, median of the "
               "per-period p50 / largest per-period p99)\n";
  d.stop();
  b.matcher.detach();
}

// --- sustained throughput

struct RateOutcome {
  double rate = 0, achieved = 0;
  std::uint64_t published = 0, received_daemon = 0, lost = 0, adsb = 0;
  double first_p50 = NAN, last_p50 = NAN, p99 = NAN;
  bool ok = false;
  std::string why;
};

RateOutcome sustained(Env& env, Bench& b, double rate, double duration_s) {
  Traffic tr(single_radar_traffic());
  b.matcher.reset(&tr);
  Daemon d(env, b, tr.config().sites);
  std::uint64_t j = 0, m = 0;
  const auto w = stream(b, tr, j, 2 * static_cast<std::uint64_t>(tr.config().tracks), 2000.0, m);  // warm-up
  j += w.plots;
  drain(b, std::chrono::seconds(10));
  const std::uint64_t before = b.matcher.size();
  const StreamResult s = stream(b, tr, j, static_cast<std::uint64_t>(rate * duration_s), rate, m);
  drain(b, std::chrono::seconds(30));
  const std::uint64_t published = b.matcher.size();
  b.wait_counter("plot.received", published, std::chrono::seconds(3));
  RateOutcome o;
  o.rate = rate;
  o.achieved = s.achieved;
  o.published = published - before;
  o.adsb = s.adsb;
  o.received_daemon = b.counter("plot.received") - before;
  const LatencyFigures f = figures(b, s);
  o.lost = f.lost;
  o.first_p50 = f.first_p50;
  o.last_p50 = f.last_p50;
  o.p99 = f.total.p99;
  const bool late = !(f.last_p50 <= 2.0 * f.first_p50 + 2000.0);  // a backlog grows by ms per s
  if (!d.running()) o.why = "radregd died";
  else if (s.achieved < 0.97 * rate) o.why = "publisher behind (" + fmt(s.achieved, 0) + "/s)";
  else if (o.received_daemon < o.published) o.why = "radregd lost input";
  else if (o.lost > 0) o.why = "FilteredTracks missing";
  else if (late) o.why = "latency growing";
  o.ok = o.why.empty();
  d.stop();
  b.matcher.detach();
  return o;
}

void section_throughput(Env& env, Bench& b) {
  const double dur = env.opt.duration_s > 0 ? env.opt.duration_s : env.opt.quick ? 10.0 : 60.0;
  std::cout << "\n== sustained throughput: paced plots for " << fmt(dur, 0)
            << " s per rate (1 radar, 1000 tracks, ADS-B for 100); pass = nothing lost and p50(last 10 %) <= "
               "2 x p50(first 10 %) + 2 ms\n";
  std::cout << "  " << pad("target/s", 9) << rpad("achieved", 9) << rpad("ADS-B/s", 8) << rpad("published", 11)
            << rpad("radregd rx", 11) << rpad("lost", 8) << rpad("p50 first", 10) << rpad("p50 last", 10) << rpad("p99", 10)
            << "   verdict\n";
  double best = 0;
  auto row = [&](double rate) {
    RateOutcome o;
    try {
      o = sustained(env, b, rate, dur);
    } catch (const std::exception& e) {
      std::cout << "  " << fmt(rate, 0) << ": " << e.what() << "\n";
      g_problem = true;
      return false;
    }
    std::cout << "  " << pad(fmt(o.rate, 0), 9) << rpad(fmt(o.achieved, 0), 9)
              << rpad(fmt(static_cast<double>(o.adsb) / dur, 0), 8) << rpad(std::to_string(o.published), 11)
              << rpad(std::to_string(o.received_daemon), 11) << rpad(std::to_string(o.lost), 8) << rpad(us(o.first_p50), 10)
              << rpad(us(o.last_p50), 10) << rpad(us(o.p99), 10) << "   " << (o.ok ? "ok" : "FAIL: " + o.why) << std::endl;
    if (o.ok) best = std::max(best, rate);
    return o.ok;
  };
  const std::vector<double> rates{5000, 10000, 20000, 30000, 40000, 50000, 60000, 80000};
  double failed = 0;
  for (double rate : rates)
    if (!row(rate)) {
      failed = rate;
      break;
    }
  // one bisection step between the last rate kept and the first one lost
  if (failed > 0 && failed - best >= 5000) row(std::round((best + failed) / 2 / 1000) * 1000);
  std::cout << "  highest sustained rate: " << (best > 0 ? fmt(best, 0) + " plots/s" : "none of the rates tried") << "\n";
}

// --- memory

void section_memory(Env& env, Bench& b) {
  // paced below the sustained rate so that radregd takes everything (the window fills with all of it)
  const double window_s = env.opt.quick ? 120.0 : 1200.0;
  const double data_s = window_s + 120.0;
  const double rate = 4000.0;
  TrafficConfig c;
  for (int r = 0; r < 10; ++r) c.sites.push_back(Geodetic{46.3 + 1.4 * (r / 5), 6.2 + 2.0 * (r % 5), 500.0});
  c.tracks = 4000;
  c.adsb_every = 4;
  c.adsb_period_s = 2.0;
  c.seed = 11;
  c.lifetime_s = std::max(1200.0, data_s + 300.0);
  c.no_end_s = data_s;  // no track ends during the run: 4000 live tracks
  Traffic tr(c);
  const auto n = static_cast<std::uint64_t>(data_s * tr.plot_data_rate());
  std::cout << "\n== memory: radregd with " << c.tracks << " tracks over " << c.sites.size() << " radars, ADS-B for "
            << tr.adsb_aircraft() << ", bias window " << fmt(window_s, 0) << " s filled (" << fmt(data_s, 0) << " s of data, "
            << n << " plots at " << fmt(rate, 0) << "/s)\n";
  b.matcher.reset(&tr);
  Daemon d(env, b, c.sites, "\"window_s\": " + fmt(window_s, 0));
  const ProcMem idle = proc_mem(d.pid());
  std::uint64_t m = 0;
  const StreamResult s = stream(b, tr, 0, n, rate, m);
  drain(b, std::chrono::seconds(60));
  b.wait_counter("plot.received", s.plots, std::chrono::seconds(3));
  // let the worker finish a recompute on the full window
  std::this_thread::sleep_for(std::chrono::seconds(env.opt.quick ? 3 : 8));
  const ProcMem full = proc_mem(d.pid());
  const LatencyFigures f = figures(b, s);
  std::size_t tracks = 0, assoc = 0;
  if (const auto st = b.status())
    for (const auto& ss : st->sensors()) {
      tracks += ss.tracks();
      assoc += ss.associated_tracks();
    }
  std::uint64_t points = 0;
  double span = 0;
  const auto bs = b.biases();
  std::string ids;
  for (const auto& [id, x] : bs) {
    points += x.points;
    span = std::max(span, x.to - x.from);
    ids += (ids.empty() ? "" : ",") + std::to_string(id);
  }
  std::cout << "  radregd VmHWM (peak RSS): " << fmt(full.hwm_mb, 1) << " MiB (VmRSS now " << fmt(full.rss_mb, 1)
            << " MiB; after start-up, before data: " << fmt(idle.hwm_mb, 1) << " MiB)\n";
  std::cout << "  live tracks " << tracks << ", associated " << assoc << "; last BiasEstimates: " << bs.size() << " radars (" << ids << "), "
            << points << " pairs in all, longest window " << fmt(span, 0) << " s; plot.received " << b.counter("plot.received")
            << " of " << s.plots << ", adsb.received " << b.counter("adsb.received") << " of " << s.adsb
            << ", FilteredTracks lost " << f.lost << ", achieved " << fmt(s.achieved, 0) << " plots/s, p50 "
            << us(f.total.p50) << " p99 " << us(f.total.p99) << "\n";
  d.stop();
  b.matcher.detach();
}

// --- lib micro-benchmarks

struct Micro {
  const char* program;
  const char* filter;
  const char* what;
};

void section_lib(Env& env) {
  std::cout << "\n== lib micro-benchmarks (Google Benchmark, --benchmark_min_time=0.2, " << env.opt.build_dir << "/tests/bench)\n";
  const std::vector<Micro> micro{
      {"bench_tracking", "BM_(Cv|Imm|EmaImm|AlphaBeta)Update$", "filter update per plot"},
      {"bench_association", "BM_AssociateScan(Ingest)?/(100|500)$", "association per scan (100 / 500 targets)"},
      {"bench_registration", "BM_(EstimateBiasCartesian|EstimateBiasPolar|RigidPipeline|Polar)$",
       "bias estimation per 100 tracks (~17k pairs)"},
      {"bench_asterix", "BM_Decode", "ASTERIX decode per record"},
      {"bench_engine", "BM_", "radregd's hot path without DDS: RadarEngine::on_plot, type adapter"},
  };
  for (const auto& mb : micro) {
    const fs::path exe = fs::path(env.opt.build_dir) / "tests" / "bench" / mb.program;
    std::cout << "  " << mb.what << " [" << mb.program << "]\n";
    if (!fs::exists(exe)) {
      std::cout << "    (not built: " << exe.string() << ")\n";
      continue;
    }
    const std::string cmd = exe.string() + " --benchmark_filter='" + mb.filter +
                            "' --benchmark_min_time=0.2 --benchmark_format=json 2>/dev/null";
    std::string out;
    if (FILE* p = popen(cmd.c_str(), "r")) {
      char buf[4096];
      std::size_t k;
      while ((k = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, k);
      pclose(p);
    }
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(out);
    } catch (const std::exception&) {
      std::cout << "    (no JSON output from " << exe.string() << ")\n";
      continue;
    }
    for (const auto& bm : j.value("benchmarks", nlohmann::json::array())) {
      const std::string name = bm.value("name", "?");
      const std::string unit = bm.value("time_unit", "ns");
      std::ostringstream line;
      line << "    " << pad(name, 30) << rpad(fmt(bm.value("real_time", 0.0), 2) + " " + unit, 14) << "  (cpu "
           << fmt(bm.value("cpu_time", 0.0), 2) << " " << unit << ")";
      if (bm.contains("items_per_second"))
        line << "  = " << fmt(1e9 / bm["items_per_second"].get<double>(), 0) << " ns per item";
      if (bm.contains("records/s")) line << "  = " << fmt(1e9 / bm["records/s"].get<double>(), 0) << " ns per record";
      if (bm.contains("plots_per_scan")) line << "  (" << fmt(bm["plots_per_scan"].get<double>(), 0) << " plots/scan)";
      if (bm.contains("pairs")) line << "  (" << fmt(bm["pairs"].get<double>(), 0) << " pairs)";
      std::cout << line.str() << "\n";
    }
  }
}

// ------------------------------------------------------------------------------------------------

std::string source_dir_of(const std::string& build_dir) {
  std::ifstream in(fs::path(build_dir) / "CMakeCache.txt");
  std::string line;
  const std::string key = "CMAKE_HOME_DIRECTORY:INTERNAL=";
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return line.substr(key.size());
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  try {
    if (!parse(argc, argv, opt)) {
      usage();
      return 2;
    }
  } catch (const std::exception& e) {
    std::cerr << "radreg-bench: " << e.what() << "\n";
    usage();
    return 2;
  }
  setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  const fs::path self = fs::read_symlink("/proc/self/exe");
  if (opt.build_dir.empty()) opt.build_dir = self.parent_path().parent_path().string();
  if (opt.profiles.empty()) {
    const std::string src = source_dir_of(opt.build_dir);
    if (!src.empty() && fs::exists(fs::path(src) / "config" / "fastdds-loopback.xml"))
      opt.profiles = (fs::path(src) / "config" / "fastdds-loopback.xml").string();
    else if (fs::exists("/etc/radreg/fastdds-loopback.xml"))
      opt.profiles = "/etc/radreg/fastdds-loopback.xml";
  }
  if (opt.profiles.empty() || !fs::exists(opt.profiles)) {
    std::cerr << "radreg-bench: no loopback profile found (use --profiles)\n";
    return 2;
  }
  opt.profiles = fs::absolute(opt.profiles).string();
  if (opt.pong) {
    try {
      return run_pong(opt);
    } catch (const std::exception& e) {
      std::cerr << "radreg-bench --pong: " << e.what() << "\n";
      return 1;
    }
  }
  prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0);  // precise pacing
  signal(SIGINT, on_fatal_signal);
  signal(SIGTERM, on_fatal_signal);
  signal(SIGPIPE, SIG_IGN);

  Env env;
  env.opt = opt;
  env.radregd = (fs::path(opt.build_dir) / "daemon" / "radregd").string();
  env.tmp = fs::temp_directory_path() / ("radreg-bench-" + std::to_string(getpid()));
  fs::create_directories(env.tmp);
  const auto want = [&](const char* s) { return opt.only.empty() || opt.only == s; };
  const auto t_start = Clock::now();

  std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  std::cout << "radreg-bench " << (opt.quick ? "(quick) " : "") << date << "\n";
  print_machine();
  std::cout << "build: " << opt.build_dir << "; DDS domain " << opt.domain << ", profile " << opt.profiles << " ("
            << (opt.participant_profile.empty() ? "its default participant profile"
                                                : "participant profile " + opt.participant_profile)
            << ")\n";
  std::cout.flush();

  int rc = 0;
  try {
    const bool need_dds = want("dds") || want("daemon") || want("throughput") || want("memory");
    if (need_dds && !fs::exists(env.radregd) && !(opt.only == "dds"))
      throw std::runtime_error("no radregd at " + env.radregd + " (build it, or give --build-dir)");
    std::unique_ptr<Bench> bench;
    if (need_dds) bench = std::make_unique<Bench>(opt.domain, opt.profiles, opt.participant_profile);
    std::optional<DdsFigures> dds_fig;
    if (want("dds") || opt.only == "daemon") dds_fig = section_dds(env, *bench);
    std::cout.flush();
    if (want("daemon")) section_daemon(env, *bench, dds_fig);
    std::cout.flush();
    if (want("throughput")) section_throughput(env, *bench);
    std::cout.flush();
    if (want("memory")) section_memory(env, *bench);
    std::cout.flush();
    bench.reset();
    if (want("lib")) section_lib(env);
  } catch (const std::exception& e) {
    std::cerr << "radreg-bench: " << e.what() << "\n";
    rc = 1;
  }
  std::cout << "\n(total " << fmt(seconds_since(t_start), 0) << " s";
  const bool keep = opt.keep || rc != 0 || g_problem;
  if (keep) std::cout << "; configs and logs in " << env.tmp.string();
  std::cout << ")\n";
  if (!keep) fs::remove_all(env.tmp);
  return rc;
}
