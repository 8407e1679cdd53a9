// radreg-asterix-out: radreg's corrected, filtered tracks out as ASTERIX. Subscribes to
// radreg/FilteredTrack and sends one CAT062 system track record per update (conversion rules:
// lib/asterix/track_out.hpp), each in its own data block, to UDP (unicast or multicast) and/or a
// raw .ast file. Counts what it could not send; measures the latency from the sample's arrival
// to the datagram's send, and from radregd's receipt of the plot (plot_received_unix_s, host
// clock) to the send; prints a summary on stderr at exit, and as JSON with --stats-json.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "asterix/encoder.hpp"
#include "asterix/track_out.hpp"
#include "common/args.hpp"
#include "dds/adapter.hpp"
#include "dds/node.hpp"
#include "dds/reader.hpp"
#include "radregPubSubTypes.h"
#include "sink.hpp"

using namespace radreg;
namespace ax = radreg::asterix;
namespace rd = radreg::dds;
using Clock = std::chrono::steady_clock;

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

void usage() {
  std::cerr
      << "usage: radreg-asterix-out (--out-udp ADDR:PORT [--ttl N] [--interface IFADDR] | --out-file FILE.ast)...\n"
         "                          [--sac N] [--sic N] [--service-id N] [--sensor ID] [--release-after S]\n"
         "                          [--domain N] [--profiles XML] [--wait-writers N [--wait-timeout S]]\n"
         "                          [--idle-exit S] [--stats-json FILE]\n"
         "  --out-udp ADDR:PORT  send every CAT062 data block as one datagram (a multicast ADDR: --ttl,\n"
         "                       default 1, and --interface, the outgoing interface's IPv4 address)\n"
         "  --out-file FILE      append the data blocks to a raw .ast file (both outputs may be given)\n"
         "  --sac N --sic N      I062/010 of the records, the SDPS's identification (default 0/1)\n"
         "  --service-id N       I062/015 (default 1)\n"
         "  --sensor ID          only the tracks of this radar (default: every radar)\n"
         "  --release-after S    a system track number (I062/040) is freed S seconds after its track's\n"
         "                       last update (default 120)\n"
         "  --wait-writers N     wait (--wait-timeout S, default 30) for N FilteredTrack writers first\n"
         "  --idle-exit S        exit S seconds after the last FilteredTrack (once one came)\n"
         "  --stats-json FILE    write the counters and latencies as JSON at exit\n";
}

struct Options {
  std::string out_udp, out_file, iface, profiles, stats_json;
  int ttl = 1, sac = 0, sic = 1, service_id = 1, domain = 0, sensor = -1, wait_writers = 0;
  double release_after = 120.0, wait_timeout = 30.0, idle_exit = 0.0;
  bool help = false;
};

Options parse_options(int argc, char** argv) {
  Options o;
  for (Args a(argc, argv); a.next();) {
    if (a.is("--out-udp")) o.out_udp = a.value();
    else if (a.is("--out-file")) o.out_file = a.value();
    else if (a.is("--ttl")) o.ttl = a.int_value();
    else if (a.is("--interface")) o.iface = a.value();
    else if (a.is("--sac")) o.sac = a.int_value();
    else if (a.is("--sic")) o.sic = a.int_value();
    else if (a.is("--service-id")) o.service_id = a.int_value();
    else if (a.is("--sensor")) o.sensor = a.int_value();
    else if (a.is("--release-after")) o.release_after = a.double_value();
    else if (a.is("--domain")) o.domain = a.int_value();
    else if (a.is("--profiles")) o.profiles = a.value();
    else if (a.is("--wait-writers")) o.wait_writers = a.int_value();
    else if (a.is("--wait-timeout")) o.wait_timeout = a.double_value();
    else if (a.is("--idle-exit")) o.idle_exit = a.double_value();
    else if (a.is("--stats-json")) o.stats_json = a.value();
    else if (a.is("--help") || a.is("-h")) o.help = true;
    else throw UsageError("unknown option " + a.flag());
  }
  if (o.help) return o;
  auto octet = [](int v) { return v >= 0 && v <= 255; };
  if (o.out_udp.empty() && o.out_file.empty()) throw UsageError("give --out-udp and/or --out-file");
  if (!octet(o.sac) || !octet(o.sic) || !octet(o.service_id) || !octet(o.ttl))
    throw UsageError("--sac, --sic, --service-id and --ttl take 0..255");
  if (o.release_after <= 0) throw UsageError("--release-after: a positive number of seconds");
  return o;
}

double wall_now() { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); }

/// Latency samples (µs), the first million kept; percentiles at the end.
struct Latencies {
  std::vector<double> us;
  void add(double v) {
    if (us.size() < 1'000'000) us.push_back(v);
  }
  nlohmann::json summary() {
    if (us.empty()) return nullptr;
    std::sort(us.begin(), us.end());
    auto q = [&](double p) { return us[std::min(us.size() - 1, static_cast<std::size_t>(p * static_cast<double>(us.size())))]; };
    return {{"n", us.size()}, {"p50_us", q(0.5)}, {"p99_us", q(0.99)}, {"max_us", us.back()}};
  }
};

/// The conversion and the outputs, run on the DDS listener thread for every sample.
class Output {
 public:
  Output(const Options& o, ax::TrackOutConfig cfg) : cfg_(cfg), numbers_(cfg.release_after_s), sensor_(o.sensor) {
    if (!o.out_udp.empty()) udp_ = std::make_unique<asterix_out::UdpSink>(o.out_udp, o.ttl, o.iface);
    if (!o.out_file.empty()) file_ = std::make_unique<asterix_out::FileSink>(o.out_file);
    block_.reserve(256);
  }

  void on_track(const msg::FilteredTrack& m) {
    const auto t_in = Clock::now();
    std::lock_guard lk(mu_);
    if (stopped_) return;
    last_ = t_in;
    ++received_;
    if (sensor_ >= 0 && m.sensor_id() != static_cast<std::uint32_t>(sensor_)) {
      ++other_sensor_;
      return;
    }
    const FilteredTrack t = rd::from_msg(m);
    const auto n = numbers_.assign(t);
    if (!n) {
      ++no_number_;
      return;
    }
    const ax::cat062::Record r = ax::to_cat062(t, cfg_, *n);
    block_.clear();
    if (auto e = ax::encode_block<ax::cat062::Record>({&r, 1}, block_)) {
      if (encode_errors_++ < 5) std::cerr << "radreg-asterix-out: cannot encode track " << t.sensor << "/" << t.track_number << ": " << e->to_string() << "\n";
      return;
    }
    if (udp_) {
      if (udp_->send(block_)) ++sent_udp_;
      else if (send_errors_++ < 5) std::cerr << "radreg-asterix-out: send: " << std::strerror(udp_->last_errno()) << "\n";
    }
    if (file_) {
      if (file_->write(block_)) ++written_file_;
      else ++file_errors_;
    }
    const auto t_out = Clock::now();
    in_to_out_.add(std::chrono::duration<double, std::micro>(t_out - t_in).count());
    if (m.plot_received_unix_s() > 0) plot_to_out_.add((wall_now() - m.plot_received_unix_s()) * 1e6);
  }

  std::optional<Clock::time_point> last() {
    std::lock_guard lk(mu_);
    return last_;
  }
  void stop() {
    std::lock_guard lk(mu_);
    stopped_ = true;
  }
  void flush() {
    std::lock_guard lk(mu_);
    if (file_) file_->flush();
  }
  bool clean() {
    std::lock_guard lk(mu_);
    return encode_errors_ == 0 && send_errors_ == 0 && file_errors_ == 0 && no_number_ == 0;
  }
  nlohmann::json stats() {
    std::lock_guard lk(mu_);
    return {{"counters",
             {{"track.received", received_}, {"track.other_sensor", other_sensor_}, {"cat062.sent_udp", sent_udp_},
              {"cat062.written_file", written_file_}, {"cat062.encode_errors", encode_errors_},
              {"cat062.no_track_number", no_number_}, {"udp.send_errors", send_errors_}, {"file.write_errors", file_errors_},
              {"system_tracks.live", numbers_.live()}}},
            {"latency", {{"sample_to_send", in_to_out_.summary()}, {"plot_received_to_send", plot_to_out_.summary()}}}};
  }

 private:
  std::mutex mu_;
  ax::TrackOutConfig cfg_;
  ax::SystemTrackNumbers numbers_;
  int sensor_;
  std::unique_ptr<asterix_out::UdpSink> udp_;
  std::unique_ptr<asterix_out::FileSink> file_;
  std::vector<std::uint8_t> block_;
  std::optional<Clock::time_point> last_;
  bool stopped_ = false;
  std::uint64_t received_ = 0, other_sensor_ = 0, sent_udp_ = 0, written_file_ = 0, encode_errors_ = 0, no_number_ = 0,
                send_errors_ = 0, file_errors_ = 0;
  Latencies in_to_out_, plot_to_out_;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const int rc = parse_command_line("radreg-asterix-out", usage, [&] { return parse_options(argc, argv); }, o); rc >= 0)
    return rc;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    ax::TrackOutConfig cfg;
    cfg.sdps = ax::DataSourceId{static_cast<std::uint8_t>(o.sac), static_cast<std::uint8_t>(o.sic)};
    cfg.service_id = static_cast<std::uint8_t>(o.service_id);
    cfg.release_after_s = o.release_after;
    Output out(o, cfg);  // the outputs first, so that a bad address or file fails fast

    rd::NodeOptions no;
    no.domain_id = o.domain;
    no.profiles_file = o.profiles;
    no.name = "radreg-asterix-out";
    rd::Node node(no);
    auto* topic = node.topic(rd::kTopicFilteredTrack, rd::fdds::TypeSupport(new msg::FilteredTrackPubSubType()));
    auto listener = rd::make_listener<msg::FilteredTrack>([&](const msg::FilteredTrack& m) { out.on_track(m); });
    auto* reader = node.reader(topic, rd::Stream::kTracks, listener.get(), 2000);
    if (o.wait_writers > 0 &&
        !rd::Node::wait_matched(reader, o.wait_writers, std::chrono::milliseconds(static_cast<long long>(o.wait_timeout * 1000)))) {
      std::cerr << "radreg-asterix-out: no FilteredTrack writer matched within " << o.wait_timeout << " s on domain " << o.domain << "\n";
      return 3;
    }
    std::cerr << "radreg-asterix-out: ready: " << (o.out_udp.empty() ? "" : "udp " + o.out_udp + " ")
              << (o.out_file.empty() ? "" : "file " + o.out_file) << std::endl;
    while (!g_stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      const auto last = out.last();
      if (o.idle_exit > 0 && last && Clock::now() - *last > std::chrono::duration<double>(o.idle_exit)) break;
    }
    out.stop();  // a late sample is not counted after the summary
    out.flush();
    const nlohmann::json st = out.stats();
    std::cerr << "radreg-asterix-out: " << st.dump() << "\n";
    if (!o.stats_json.empty()) {
      std::ofstream f(o.stats_json);
      f << st.dump(2) << "\n";
      if (!f) throw std::runtime_error(o.stats_json + ": cannot write");
    }
    return out.clean() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "radreg-asterix-out: " << e.what() << "\n";
    return 1;
  }
}
