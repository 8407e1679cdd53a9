// radreg-record: writes what radregd publishes (FilteredTrack, BiasEstimate, DaemonStatus) to a
// JSON-lines file (format: tools/common/recording.hpp) until SIGINT/SIGTERM, --duration, or
// --idle-exit seconds without a new sample once samples have arrived.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include "common/args.hpp"
#include "io/recording.hpp"
#include "dds/adapter.hpp"
#include "dds/node.hpp"
#include "dds/reader.hpp"
#include "radregPubSubTypes.h"

using namespace radreg;

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

struct Sink {
  std::mutex mu;
  std::ofstream out;
  std::atomic<std::size_t> tracks{0}, biases{0}, status{0};
  std::atomic<std::int64_t> last_ns{0};
  void line(const nlohmann::json& j) {
    const std::string s = j.dump();
    std::lock_guard lk(mu);
    out << s << '\n';
  }
  /// --idle-exit counts from the last FilteredTrack (status samples keep coming while idle)
  void touch() { last_ns = std::chrono::steady_clock::now().time_since_epoch().count(); }
};

void usage() {
  std::cerr << "usage: radreg-record --out FILE [--domain N] [--profiles XML] [--duration S] [--idle-exit S]\n";
}
}  // namespace

int main(int argc, char** argv) {
  std::string out_path, profiles;
  int domain = 0;
  double duration = 0, idle_exit = 0;
  if (const int rc = parse_arguments("radreg-record", usage, [&] {
        for (Args a(argc, argv); a.next();) {
          if (a.is("--out")) out_path = a.value();
          else if (a.is("--domain")) domain = a.int_value();
          else if (a.is("--profiles")) profiles = a.value();
          else if (a.is("--duration")) duration = a.double_value();
          else if (a.is("--idle-exit")) idle_exit = a.double_value();
          else throw UsageError("unknown option " + a.flag());
        }
      });
      rc >= 0)
    return rc;
  if (out_path.empty()) { usage(); return 2; }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    Sink sink;
    sink.out.open(out_path);
    if (!sink.out) throw std::runtime_error(out_path + ": cannot write");
    sink.out.precision(17);
    radreg::dds::NodeOptions o;
    o.domain_id = domain;
    o.profiles_file = profiles;
    o.name = "radreg-record";
    radreg::dds::Node node(o);
    auto* t_track = node.topic(radreg::dds::kTopicFilteredTrack, radreg::dds::fdds::TypeSupport(new msg::FilteredTrackPubSubType()));
    auto* t_bias = node.topic(radreg::dds::kTopicBiasEstimate, radreg::dds::fdds::TypeSupport(new msg::BiasEstimatePubSubType()));
    auto* t_status = node.topic(radreg::dds::kTopicDaemonStatus, radreg::dds::fdds::TypeSupport(new msg::DaemonStatusPubSubType()));
    auto lt = radreg::dds::make_listener<msg::FilteredTrack>([&](const msg::FilteredTrack& m) {
      auto j = to_json(radreg::dds::from_msg(m));
      j["plot_received_unix_s"] = m.plot_received_unix_s();
      sink.line(j);
      ++sink.tracks;
      sink.touch();
    });
    auto lb = radreg::dds::make_listener<msg::BiasEstimate>([&](const msg::BiasEstimate& m) { sink.line(to_json(radreg::dds::from_msg(m))); ++sink.biases; });
    auto ls = radreg::dds::make_listener<msg::DaemonStatus>([&](const msg::DaemonStatus& m) {
      nlohmann::json j{{"topic", "DaemonStatus"}, {"instance", m.instance()}, {"t", m.time_unix_s()},
                       {"uptime_s", m.uptime_s()}, {"latency_p50_us", m.latency_p50_us()},
                       {"latency_p99_us", m.latency_p99_us()}, {"latency_max_us", m.latency_max_us()}};
      for (const auto& c : m.counters()) j["counters"][c.name().to_string()] = c.value();
      sink.line(j);
      ++sink.status;
    });
    node.reader(t_track, radreg::dds::Stream::kTracks, lt.get(), 2000);
    node.reader(t_bias, radreg::dds::Stream::kState, lb.get());
    node.reader(t_status, radreg::dds::Stream::kState, ls.get());
    const auto t0 = std::chrono::steady_clock::now();
    std::cerr << "radreg-record: recording to " << out_path << " (domain " << domain << ")\n";
    while (!g_stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      const auto now = std::chrono::steady_clock::now();
      if (duration > 0 && now - t0 > std::chrono::duration<double>(duration)) break;
      const auto last = sink.last_ns.load();
      if (idle_exit > 0 && sink.tracks > 0 &&
          now.time_since_epoch().count() - last > static_cast<std::int64_t>(idle_exit * 1e9))
        break;
    }
    // FilteredTrack is best-effort: say how many the network lost (gaps in each writer's sequence)
    const std::uint64_t lost = lt->lost();
    node.participant()->delete_contained_entities();
    std::lock_guard lk(sink.mu);
    sink.out.flush();
    std::cerr << "radreg-record: " << sink.tracks << " tracks (" << lost << " lost on the way), "
              << sink.biases << " bias estimates, " << sink.status << " status samples\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "radreg-record: " << e.what() << "\n";
    return 1;
  }
}
