// radreg-asterix: ASTERIX in (UDP unicast/multicast, or a .pcap/.ast/.gps replay), radreg samples
// out on DDS: CAT048 target reports -> radreg/RadarPlot, CAT021 ADS-B reports -> radreg/AdsbReport
// (conversion rules: tools/asterix/bridge.hpp). Counts every record dropped by reason; prints a
// summary on stderr periodically and at exit. The pieces: bridge.hpp (ASTERIX -> samples),
// replay.hpp (recordings and their pacing), udp.hpp (the live socket); this file wires them to DDS.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "asterix/recording.hpp"
#include "bridge.hpp"
#include "common/args.hpp"
#include "dds/adapter.hpp"
#include "dds/node.hpp"
#include "radregPubSubTypes.h"
#include "replay.hpp"
#include "udp.hpp"

using namespace radreg;
namespace ax = radreg::asterix;
using Clock = std::chrono::steady_clock;

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

void usage() {
  std::cerr
      << "usage: radreg-asterix --config FILE (--listen ADDR:PORT [--group MCAST [--interface IFADDR]]\n"
         "                      | --replay FILE [--format pcap|ast|gps] [--speed X | --asap])\n"
         "                      [--date YYYY-MM-DD] [--domain N] [--profiles XML] [--wait-readers N]\n"
         "                      [--idle-exit S] [--stats-period S] [--stats-json FILE] [--udp-port N]\n"
         "  --config FILE      bridge config: dds, date, radars (SAC/SIC -> id, site); see config/asterix-bridge.json\n"
         "  --listen ADDR:PORT receive UDP datagrams on this address (0.0.0.0 or empty: any)\n"
         "  --group MCAST      join this IPv4 multicast group (on --interface IFADDR, default any)\n"
         "  --replay FILE      replay a recording: .pcap (UDP payloads), .ast (raw blocks), .gps\n"
         "  --speed X          replay X times faster than recorded; --asap (default): as fast as possible\n"
         "  --max-rate N       at most N samples/s published in a replay (default 20000)\n"
         "  --udp-port N       .pcap: only datagrams to this UDP port\n"
         "  --date YYYY-MM-DD  UTC date of the first time of day (overrides the config's \"date\");\n"
         "                     without one: the pcap capture time, or the host clock for live UDP\n"
         "  --wait-readers N   wait (--wait-timeout S, default 30) for N readers per topic before\n"
         "                     reading input (default 1 for a replay, 0 live)\n"
         "  --idle-exit S      live: exit S seconds after the last datagram\n"
         "  --stats-period S   print a one-line summary every S seconds (default 10, 0: never)\n"
         "  --stats-json FILE  write the counters as JSON at exit\n";
}

struct Options {
  std::string config_path, listen, group, iface, replay, format, date_arg, profiles, stats_json;
  double speed = 0.0, max_rate = 20000.0, idle_exit = 0.0, stats_period = 10.0, wait_timeout = 30.0;
  int domain = -1, wait_readers = -1, udp_port = -1;
  bool help = false;
};

Options parse_options(int argc, char** argv) {
  Options o;
  for (Args a(argc, argv); a.next();) {
    if (a.is("--config")) o.config_path = a.value();
    else if (a.is("--listen")) o.listen = a.value();
    else if (a.is("--group")) o.group = a.value();
    else if (a.is("--interface")) o.iface = a.value();
    else if (a.is("--replay")) o.replay = a.value();
    else if (a.is("--format")) o.format = a.value();
    else if (a.is("--speed")) o.speed = a.double_value();
    else if (a.is("--asap")) o.speed = 0.0;
    else if (a.is("--max-rate")) o.max_rate = a.double_value();
    else if (a.is("--udp-port")) o.udp_port = a.int_value();
    else if (a.is("--date")) o.date_arg = a.value();
    else if (a.is("--domain")) o.domain = a.int_value();
    else if (a.is("--profiles")) o.profiles = a.value();
    else if (a.is("--wait-readers")) o.wait_readers = a.int_value();
    else if (a.is("--wait-timeout")) o.wait_timeout = a.double_value();
    else if (a.is("--idle-exit")) o.idle_exit = a.double_value();
    else if (a.is("--stats-period")) o.stats_period = a.double_value();
    else if (a.is("--stats-json")) o.stats_json = a.value();
    else if (a.is("--help") || a.is("-h")) o.help = true;
    else throw UsageError("unknown option " + a.flag());
  }
  if (o.help) return o;
  if (o.config_path.empty() || (o.listen.empty() == o.replay.empty()) || o.speed < 0 || o.max_rate <= 0 ||
      (!o.group.empty() && o.listen.empty()) ||
      (!o.format.empty() && o.format != "pcap" && o.format != "ast" && o.format != "gps"))
    throw UsageError("give --config and one of --listen and --replay (see below)");
  return o;
}

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// A recording read and split into units (the units point into `file`).
struct Recording {
  std::vector<std::uint8_t> file;
  ax::PcapCapture cap;
  ax::BlockRecording blocks;
  std::vector<bridge::ReplayUnit> units;
};

void load_recording(Options& o, bool dated, Recording& rec) {
  rec.file = read_file(o.replay);
  if (o.format.empty()) {
    const std::string ext = std::filesystem::path(o.replay).extension().string();
    if (ext == ".pcap" || ext == ".cap") o.format = "pcap";
    else if (ext == ".gps") o.format = "gps";
    else if (ext == ".ast" || ext == ".asterix" || ext == ".raw") o.format = "ast";
    else throw std::runtime_error(o.replay + ": unknown recording type (use --format pcap|ast|gps)");
  }
  std::optional<ax::DecodeError> err;
  if (o.format == "pcap") {
    rec.cap = ax::parse_pcap(rec.file);
    err = rec.cap.error;
    rec.units = bridge::pcap_units(rec.cap, o.udp_port);
    std::cerr << "radreg-asterix: " << o.replay << ": " << rec.cap.frames << " frames, " << rec.cap.datagrams.size()
              << " UDP datagrams (" << rec.units.size() << " replayed), skipped: " << rec.cap.skipped_non_udp
              << " not UDP, " << rec.cap.skipped_fragments << " fragments, " << rec.cap.skipped_truncated << " truncated\n";
  } else {
    rec.blocks = o.format == "gps" ? ax::parse_gps(rec.file) : ax::parse_ast(rec.file);
    err = rec.blocks.error;
    rec.units = o.format == "gps" ? bridge::gps_units(rec.blocks) : bridge::ast_units(rec.blocks);
    std::cerr << "radreg-asterix: " << o.replay << ": " << rec.units.size() << " data blocks\n";
  }
  if (err) std::cerr << "radreg-asterix: " << o.replay << ": recording parse stopped early: " << err->to_string() << "\n";
  if (!dated && o.format != "pcap")
    std::cerr << "radreg-asterix: warning: no date (--date or \"date\" in the config): records of a " << o.format
              << " file cannot be timed and will be dropped\n";
}

/// The bridge's DDS side: the two writers, and the sinks that publish on them.
struct Publisher {
  radreg::dds::Node node;
  radreg::dds::fdds::DataWriter* plots = nullptr;
  radreg::dds::fdds::DataWriter* adsb = nullptr;
  std::uint64_t write_failed = 0, samples = 0;

  explicit Publisher(const radreg::dds::NodeOptions& o) : node(o) {
    using radreg::dds::fdds::TypeSupport;
    plots = node.writer(node.topic(radreg::dds::kTopicRadarPlot, TypeSupport(new msg::RadarPlotPubSubType())),
                        radreg::dds::Stream::kSamples, 5000);
    adsb = node.writer(node.topic(radreg::dds::kTopicAdsbReport, TypeSupport(new msg::AdsbReportPubSubType())),
                       radreg::dds::Stream::kSamples, 5000);
  }
  bool wait_readers(int n, double timeout_s) {
    const auto to = std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000));
    return radreg::dds::Node::wait_matched(plots, n, to) && radreg::dds::Node::wait_matched(adsb, n, to);
  }
  void connect(bridge::Bridge& br) {
    br.set_sinks([this, &br](const RadarPlot& p) { write(br, plots, radreg::dds::to_msg(p), "dds.plot.write_failed"); },
                 [this, &br](const AdsbReport& a) { write(br, adsb, radreg::dds::to_msg(a), "dds.adsb.write_failed"); });
  }
  void flush() {
    plots->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
    adsb->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
  }

 private:
  template <class Msg>
  void write(bridge::Bridge& br, radreg::dds::fdds::DataWriter* w, Msg m, const char* failed) {
    if (!w->write(&m)) {
      ++write_failed;
      br.count(failed);
    }
    ++samples;
  }
};

/// Prints the one-line summary every `period_s` (0: never).
class StatsClock {
 public:
  StatsClock(double period_s, Clock::time_point t0) : period_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s))), next_(t0 + period_) {}
  void maybe_print(const bridge::Bridge& br) {
    if (period_ <= Clock::duration::zero() || Clock::now() < next_) return;
    std::cerr << "radreg-asterix: " << br.brief() << "\n";
    next_ += period_;
  }

 private:
  Clock::duration period_;
  Clock::time_point next_;
};

void run_replay(const Options& o, const Recording& rec, bridge::Bridge& br, Publisher& pub, StatsClock& stats,
                Clock::time_point t0) {
  std::cerr << "radreg-asterix: ready: replaying " << o.replay << " (" << rec.units.size() << " units)" << std::endl;
  bridge::ReplayPacer pacer(o.speed, o.max_rate, t0);
  for (const bridge::ReplayUnit& u : rec.units) {
    if (g_stop) break;
    pacer.wait(u);
    const std::uint64_t before = pub.samples;
    br.count("input.units");
    br.count("input.bytes", u.bytes.size());
    br.process(u.bytes, u.reference);
    pacer.published(pub.samples - before);
    stats.maybe_print(br);
  }
}

void run_live(const Options& o, int fd, bool dated, bridge::Bridge& br, StatsClock& stats) {
  bridge::UdpReceiver rx(fd);
  std::cerr << "radreg-asterix: ready: listening on " << o.listen << (o.group.empty() ? "" : " group " + o.group)
            << std::endl;
  std::optional<Clock::time_point> last_rx;
  std::uint64_t kernel_seen = 0, queue_seen = 0;
  auto account_drops = [&] {
    const std::uint64_t k = rx.kernel_drops(), q = rx.queue_drops();
    if (k > kernel_seen) br.count("input.dropped.kernel_buffer_full", k - kernel_seen);
    if (q > queue_seen) br.count("input.dropped.queue_full", q - queue_seen);
    if (k > kernel_seen || q > queue_seen)
      std::cerr << "radreg-asterix: warning: datagrams lost: " << k << " by the kernel (receive buffer full), " << q
                << " by the bridge (queue full) so far\n";
    kernel_seen = k;
    queue_seen = q;
  };
  std::deque<bridge::UdpReceiver::Datagram> batch;
  while (!g_stop) {
    rx.take(batch, std::chrono::milliseconds(100));
    for (const auto& d : batch) {
      last_rx = Clock::now();
      br.count("input.datagrams");
      br.count("input.bytes", d.bytes.size());
      br.process(d.bytes, dated ? std::nullopt : std::optional<Time>(d.wall));
    }
    batch.clear();
    account_drops();
    stats.maybe_print(br);
    if (o.idle_exit > 0 && last_rx && Clock::now() - *last_rx > std::chrono::duration<double>(o.idle_exit)) break;
  }
  account_drops();
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const int rc = parse_command_line("radreg-asterix", usage, [&] { return parse_options(argc, argv); }, o); rc >= 0)
    return rc;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  bridge::BridgeConfig cfg;
  try {
    cfg = bridge::load_bridge_config(o.config_path);
  } catch (const std::exception& e) {
    std::cerr << "radreg-asterix: bad config: " << e.what() << "\n";
    return 2;
  }
  std::optional<Time> date;
  if (!o.date_arg.empty() || cfg.date) {
    const std::string d = !o.date_arg.empty() ? o.date_arg : *cfg.date;
    date = bridge::parse_date(d);
    if (!date) {
      std::cerr << "radreg-asterix: --date: expected YYYY-MM-DD, got \"" << d << "\"\n";
      return 2;
    }
  }

  try {
    // --- input set-up (before DDS, so that a bad file or address fails fast)
    Recording rec;
    if (!o.replay.empty()) load_recording(o, date.has_value(), rec);
    const int fd = o.listen.empty() ? -1 : bridge::open_udp_socket(o.listen, o.group, o.iface);

    // --- DDS
    radreg::dds::NodeOptions no;
    no.domain_id = o.domain >= 0 ? o.domain : cfg.domain_id;
    no.profiles_file = !o.profiles.empty() ? o.profiles : cfg.profiles_file;
    no.participant_profile = cfg.participant_profile;
    no.name = "radreg-asterix";
    Publisher pub(no);
    const int wait_readers = o.wait_readers >= 0 ? o.wait_readers : o.replay.empty() ? 0 : 1;
    if (wait_readers > 0 && !pub.wait_readers(wait_readers, o.wait_timeout)) {
      std::cerr << "radreg-asterix: no reader matched within " << o.wait_timeout << " s on domain " << no.domain_id
                << "\n";
      return 3;
    }

    bridge::Bridge br(cfg, date, std::cerr);
    pub.connect(br);
    const auto t0 = Clock::now();
    StatsClock stats(o.stats_period, t0);
    if (!o.replay.empty()) run_replay(o, rec, br, pub, stats, t0);
    else run_live(o, fd, date.has_value(), br, stats);
    pub.flush();
    const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
    std::cerr << br.summary() << "radreg-asterix: " << pub.samples << " samples published in " << secs << " s, "
              << pub.write_failed << " write failures\n";
    if (!o.stats_json.empty()) {
      std::ofstream out(o.stats_json);
      out << br.counters_json() << "\n";
      if (!out) throw std::runtime_error(o.stats_json + ": cannot write");
    }
    return pub.write_failed == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "radreg-asterix: " << e.what() << "\n";
    return 1;
  }
}
