// radreg-asterix: ASTERIX in (UDP unicast/multicast, or a .pcap/.ast/.gps replay), radreg samples
// out on DDS: CAT048 target reports -> radreg/RadarPlot, CAT021 ADS-B reports -> radreg/AdsbReport
// (conversion rules: tools/asterix/bridge.hpp). Counts every record dropped by reason; prints a
// summary on stderr periodically and at exit.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "asterix/bridge.hpp"
#include "asterix/decoder.hpp"
#include "asterix/recording.hpp"
#include "io/json_reader.hpp"
#include "dds/adapter.hpp"
#include "dds/node.hpp"
#include "radregPubSubTypes.h"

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

bool parse_host_port(const std::string& s, in_addr& addr, std::uint16_t& port) {
  const auto colon = s.rfind(':');
  if (colon == std::string::npos) return false;
  const std::string host = s.substr(0, colon), p = s.substr(colon + 1);
  if (p.empty() || p.size() > 5 || p.find_first_not_of("0123456789") != std::string::npos) return false;
  const long v = std::stol(p);
  if (v <= 0 || v > 65535) return false;
  port = static_cast<std::uint16_t>(v);
  if (host.empty()) {
    addr.s_addr = htonl(INADDR_ANY);
    return true;
  }
  return inet_pton(AF_INET, host.c_str(), &addr) == 1;
}

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

/// One unit of replayed input: a pcap datagram or a recorded block.
struct Unit {
  std::span<const std::uint8_t> bytes;
  std::optional<double> pace_s;     ///< when it was recorded (any origin), for --speed
  std::optional<Time> reference;    ///< external time reference (pcap capture time)
};

/// First time of day in a buffer's CAT048/021/034 records (to pace raw .ast replays).
std::optional<double> first_tod(std::span<const std::uint8_t> bytes) {
  const ax::DecodeResult r = ax::decode(bytes);
  for (const auto& rec : r.records) {
    if (const auto* a = std::get_if<ax::cat048::Record>(&rec.value); a && a->time_of_day_s) return a->time_of_day_s;
    if (const auto* b = std::get_if<ax::cat021::Record>(&rec.value)) {
      if (b->toa_position_s) return b->toa_position_s;
      if (b->tomr_position_s) return b->tomr_position_s;
    }
    if (const auto* c = std::get_if<ax::cat034::Record>(&rec.value); c && c->time_of_day_s) return c->time_of_day_s;
  }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config_path, listen, group, iface, replay, format, date_arg, profiles_arg, stats_json;
  double speed = 0.0, max_rate = 20000.0, idle_exit = 0.0, stats_period = 10.0, wait_timeout = 30.0;
  int domain_arg = -1, wait_readers = -1, udp_port = -1;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) {
          usage();
          std::exit(2);
        }
        return argv[++i];
      };
      if (a == "--config") config_path = next();
      else if (a == "--listen") listen = next();
      else if (a == "--group") group = next();
      else if (a == "--interface") iface = next();
      else if (a == "--replay") replay = next();
      else if (a == "--format") format = next();
      else if (a == "--speed") speed = std::stod(next());
      else if (a == "--asap") speed = 0.0;
      else if (a == "--max-rate") max_rate = std::stod(next());
      else if (a == "--udp-port") udp_port = std::stoi(next());
      else if (a == "--date") date_arg = next();
      else if (a == "--domain") domain_arg = std::stoi(next());
      else if (a == "--profiles") profiles_arg = next();
      else if (a == "--wait-readers") wait_readers = std::stoi(next());
      else if (a == "--wait-timeout") wait_timeout = std::stod(next());
      else if (a == "--idle-exit") idle_exit = std::stod(next());
      else if (a == "--stats-period") stats_period = std::stod(next());
      else if (a == "--stats-json") stats_json = next();
      else if (a == "--help" || a == "-h") {
        usage();
        return 0;
      } else {
        std::cerr << "radreg-asterix: unknown option " << a << "\n";
        usage();
        return 2;
      }
    }
  } catch (const std::exception&) {
    std::cerr << "radreg-asterix: bad option value\n";
    usage();
    return 2;
  }
  if (config_path.empty() || (listen.empty() == replay.empty()) || speed < 0 || max_rate <= 0 ||
      (!group.empty() && listen.empty()) || (!format.empty() && format != "pcap" && format != "ast" && format != "gps")) {
    usage();
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  bridge::BridgeConfig cfg;
  try {
    cfg = bridge::load_bridge_config(config_path);
  } catch (const std::exception& e) {
    std::cerr << "radreg-asterix: bad config: " << e.what() << "\n";
    return 2;
  }
  std::optional<Time> date;
  if (!date_arg.empty() || cfg.date) {
    const std::string d = !date_arg.empty() ? date_arg : *cfg.date;
    date = bridge::parse_date(d);
    if (!date) {
      std::cerr << "radreg-asterix: --date: expected YYYY-MM-DD, got \"" << d << "\"\n";
      return 2;
    }
  }

  try {
    // --- input set-up (before DDS, so that a bad file or address fails fast)
    std::vector<std::uint8_t> file;
    std::vector<Unit> units;
    ax::PcapCapture cap;
    ax::BlockRecording blocks;
    if (!replay.empty()) {
      file = read_file(replay);
      if (format.empty()) {
        const std::string ext = std::filesystem::path(replay).extension().string();
        if (ext == ".pcap" || ext == ".cap") format = "pcap";
        else if (ext == ".gps") format = "gps";
        else if (ext == ".ast" || ext == ".asterix" || ext == ".raw") format = "ast";
        else throw std::runtime_error(replay + ": unknown recording type (use --format pcap|ast|gps)");
      }
      std::optional<ax::DecodeError> err;
      if (format == "pcap") {
        cap = ax::parse_pcap(file);
        err = cap.error;
        for (const auto& d : cap.datagrams)
          if (udp_port < 0 || d.dst_port == udp_port) units.push_back({d.payload, d.time, d.time});
        std::cerr << "radreg-asterix: " << replay << ": " << cap.frames << " frames, " << cap.datagrams.size()
                  << " UDP datagrams (" << units.size() << " replayed), skipped: " << cap.skipped_non_udp
                  << " not UDP, " << cap.skipped_fragments << " fragments, " << cap.skipped_truncated << " truncated\n";
      } else {
        blocks = format == "gps" ? ax::parse_gps(file) : ax::parse_ast(file);
        err = blocks.error;
        for (const auto& b : blocks.blocks)
          units.push_back({b.bytes, format == "gps" ? b.recording_tod_s : first_tod(b.bytes), std::nullopt});
        std::cerr << "radreg-asterix: " << replay << ": " << units.size() << " data blocks\n";
      }
      if (err) std::cerr << "radreg-asterix: " << replay << ": recording parse stopped early: " << err->to_string() << "\n";
      if (!date && format != "pcap")
        std::cerr << "radreg-asterix: warning: no date (--date or \"date\" in the config): records of a " << format
                  << " file cannot be timed and will be dropped\n";
    }

    int fd = -1;
    if (!listen.empty()) {
      in_addr addr{};
      std::uint16_t port = 0;
      if (!parse_host_port(listen, addr, port)) throw std::runtime_error("--listen: expected ADDR:PORT, got " + listen);
      fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
      if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
      const int one = 1;
      setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
      const int rcvbuf = 8 << 20;  // capped by net.core.rmem_max
      setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
      sockaddr_in sa{};
      sa.sin_family = AF_INET;
      sa.sin_port = htons(port);
      sa.sin_addr = addr;
      if (bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0)
        throw std::runtime_error("bind " + listen + ": " + std::strerror(errno));
      if (!group.empty()) {
        ip_mreq m{};
        if (inet_pton(AF_INET, group.c_str(), &m.imr_multiaddr) != 1 || !IN_MULTICAST(ntohl(m.imr_multiaddr.s_addr)))
          throw std::runtime_error("--group: not an IPv4 multicast address: " + group);
        m.imr_interface.s_addr = htonl(INADDR_ANY);
        if (!iface.empty() && inet_pton(AF_INET, iface.c_str(), &m.imr_interface) != 1)
          throw std::runtime_error("--interface: not an IPv4 address: " + iface);
        if (setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) != 0)
          throw std::runtime_error("joining " + group + ": " + std::strerror(errno));
      }
    }

    // --- DDS
    radreg::dds::NodeOptions o;
    o.domain_id = domain_arg >= 0 ? domain_arg : cfg.domain_id;
    o.profiles_file = !profiles_arg.empty() ? profiles_arg : cfg.profiles_file;
    o.participant_profile = cfg.participant_profile;
    o.name = "radreg-asterix";
    radreg::dds::Node node(o);
    using radreg::dds::fdds::TypeSupport;
    auto* w_plot = node.writer(node.topic(radreg::dds::kTopicRadarPlot, TypeSupport(new msg::RadarPlotPubSubType())),
                               radreg::dds::Stream::kSamples, 5000);
    auto* w_adsb = node.writer(node.topic(radreg::dds::kTopicAdsbReport, TypeSupport(new msg::AdsbReportPubSubType())),
                               radreg::dds::Stream::kSamples, 5000);
    if (wait_readers < 0) wait_readers = replay.empty() ? 0 : 1;
    if (wait_readers > 0) {
      const auto to = std::chrono::milliseconds(static_cast<long long>(wait_timeout * 1000));
      if (!radreg::dds::Node::wait_matched(w_plot, wait_readers, to) ||
          !radreg::dds::Node::wait_matched(w_adsb, wait_readers, to)) {
        std::cerr << "radreg-asterix: no reader matched within " << wait_timeout << " s on domain " << o.domain_id
                  << "\n";
        return 3;
      }
    }

    bridge::Bridge br(cfg, date, std::cerr);
    std::uint64_t write_failed = 0, samples = 0;
    br.set_sinks(
        [&](const RadarPlot& p) {
          msg::RadarPlot m = radreg::dds::to_msg(p);
          if (!w_plot->write(&m)) {
            ++write_failed;
            br.count("dds.plot.write_failed");
          }
          ++samples;
        },
        [&](const AdsbReport& a) {
          msg::AdsbReport m = radreg::dds::to_msg(a);
          if (!w_adsb->write(&m)) {
            ++write_failed;
            br.count("dds.adsb.write_failed");
          }
          ++samples;
        });

    const auto t0 = Clock::now();
    auto next_stats = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(stats_period));
    auto maybe_stats = [&] {
      if (stats_period <= 0 || Clock::now() < next_stats) return;
      std::cerr << "radreg-asterix: " << br.brief() << "\n";
      next_stats += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(stats_period));
    };

    if (!replay.empty()) {
      std::cerr << "radreg-asterix: ready: replaying " << replay << " (" << units.size() << " units)" << std::endl;
      std::optional<double> pace0, prev_pace;
      double unwrap = 0.0;
      const double min_gap = 1.0 / max_rate;
      auto slot = t0;
      for (const Unit& u : units) {
        if (g_stop) break;
        if (speed > 0 && u.pace_s) {
          double p = *u.pace_s + unwrap;
          if (prev_pace && p < *prev_pace - 43200.0) {  // time of day rolled over midnight
            unwrap += 86400.0;
            p += 86400.0;
          }
          prev_pace = p;
          if (!pace0) pace0 = p;
          const auto due = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>((p - *pace0) / speed));
          std::this_thread::sleep_until(std::max(due, slot));
        } else {
          std::this_thread::sleep_until(slot);
        }
        const std::uint64_t before = samples;
        br.count("input.units");
        br.count("input.bytes", u.bytes.size());
        br.process(u.bytes, u.reference);
        slot = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(min_gap * static_cast<double>(samples - before)));
        maybe_stats();
      }
    } else {
      // A receiver thread only drains the socket into a queue, so that a slow DDS write never
      // makes the kernel drop datagrams; the kernel's own drop count (SO_RXQ_OVFL) is reported.
      const int one = 1;
      setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one);
      struct Datagram {
        std::vector<std::uint8_t> bytes;
        Time wall = 0.0;
      };
      constexpr std::size_t kMaxQueue = 200000;
      std::mutex mu;
      std::condition_variable cv;
      std::deque<Datagram> queue;
      std::atomic<bool> rx_stop{false};
      std::atomic<std::uint64_t> kernel_drops{0}, queue_drops{0};
      std::thread rx([&] {
        std::vector<std::uint8_t> buf(65536);
        alignas(cmsghdr) char control[CMSG_SPACE(sizeof(std::uint32_t))];
        while (!rx_stop && !g_stop) {
          pollfd pfd{fd, POLLIN, 0};
          if (poll(&pfd, 1, 100) <= 0 || !(pfd.revents & POLLIN)) continue;
          for (;;) {
            iovec iov{buf.data(), buf.size()};
            msghdr mh{};
            mh.msg_iov = &iov;
            mh.msg_iovlen = 1;
            mh.msg_control = control;
            mh.msg_controllen = sizeof control;
            const ssize_t len = recvmsg(fd, &mh, MSG_DONTWAIT);
            if (len < 0) break;
            for (cmsghdr* c = CMSG_FIRSTHDR(&mh); c; c = CMSG_NXTHDR(&mh, c))
              if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
                std::uint32_t v = 0;
                std::memcpy(&v, CMSG_DATA(c), sizeof v);
                kernel_drops = v;  // cumulative
              }
            std::lock_guard lk(mu);
            if (queue.size() >= kMaxQueue) {
              ++queue_drops;
              continue;
            }
            queue.push_back({std::vector<std::uint8_t>(buf.begin(), buf.begin() + len), wall_now()});
          }
          cv.notify_one();
        }
      });
      std::cerr << "radreg-asterix: ready: listening on " << listen << (group.empty() ? "" : " group " + group)
                << std::endl;
      std::optional<Clock::time_point> last_rx;
      std::uint64_t kernel_seen = 0, queue_seen = 0;
      auto account_drops = [&] {
        const std::uint64_t k = kernel_drops, q = queue_drops;
        if (k > kernel_seen) br.count("input.dropped.kernel_buffer_full", k - kernel_seen);
        if (q > queue_seen) br.count("input.dropped.queue_full", q - queue_seen);
        if (k > kernel_seen || q > queue_seen)
          std::cerr << "radreg-asterix: warning: datagrams lost: " << k << " by the kernel (receive buffer full), " << q
                    << " by the bridge (queue full) so far\n";
        kernel_seen = k;
        queue_seen = q;
      };
      std::deque<Datagram> batch;
      while (!g_stop) {
        {
          std::unique_lock lk(mu);
          cv.wait_for(lk, std::chrono::milliseconds(100), [&] { return !queue.empty(); });
          batch.swap(queue);
        }
        for (const Datagram& d : batch) {
          last_rx = Clock::now();
          br.count("input.datagrams");
          br.count("input.bytes", d.bytes.size());
          br.process(d.bytes, date ? std::nullopt : std::optional<Time>(d.wall));
        }
        batch.clear();
        account_drops();
        maybe_stats();
        if (idle_exit > 0 && last_rx && Clock::now() - *last_rx > std::chrono::duration<double>(idle_exit)) break;
      }
      rx_stop = true;
      rx.join();
      account_drops();
      close(fd);
    }
    w_plot->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
    w_adsb->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
    const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
    std::cerr << br.summary() << "radreg-asterix: " << samples << " samples published in " << secs << " s, "
              << write_failed << " write failures\n";
    if (!stats_json.empty()) {
      std::ofstream out(stats_json);
      out << br.counters_json() << "\n";
      if (!out) throw std::runtime_error(stats_json + ": cannot write");
    }
    return write_failed == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "radreg-asterix: " << e.what() << "\n";
    return 1;
  }
}
