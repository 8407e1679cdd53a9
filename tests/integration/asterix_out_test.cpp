// radreg-asterix-out: radregd fed by radreg-sim, its FilteredTrack turned into CAT062 by
// radreg-asterix-out on loopback UDP and in a .ast file, both decoded back by lib/asterix: every
// FilteredTrack the probe saw is a record with its values. The latency FilteredTrack -> datagram
// is measured and printed (not asserted). DDS domain 170, loopback UDP port 31170.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "asterix/decoder.hpp"
#include "asterix/recording.hpp"
#include "asterix/track_out.hpp"
#include "harness.hpp"
#include "io/scenario_file.hpp"
#include "probe.hpp"

using namespace radreg;
using namespace radreg::test;
using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace ax = radreg::asterix;
using SteadyTime = std::chrono::steady_clock::time_point;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

/// Receives datagrams on 127.0.0.1:port on its own thread, each with its arrival time.
class UdpCapture {
 public:
  explicit UdpCapture(std::uint16_t port) {
    fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    const int buf = 8 << 20;
    setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &buf, sizeof buf);
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_port = htons(port);
    sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bound_ = bind(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == 0;
    rx_ = std::thread([this] { run(); });
  }
  ~UdpCapture() {
    stop_ = true;
    rx_.join();
    close(fd_);
  }
  bool bound() const { return bound_; }
  struct Datagram {
    std::vector<std::uint8_t> bytes;
    SteadyTime at;
  };
  std::vector<Datagram> take() {
    std::lock_guard lk(mu_);
    return got_;
  }

 private:
  void run() {
    std::vector<std::uint8_t> buf(65536);
    while (!stop_) {
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 50) <= 0) continue;
      const ssize_t n = recv(fd_, buf.data(), buf.size(), 0);
      const SteadyTime at = std::chrono::steady_clock::now();
      if (n <= 0) continue;
      std::lock_guard lk(mu_);
      got_.push_back({std::vector<std::uint8_t>(buf.begin(), buf.begin() + n), at});
    }
  }
  int fd_ = -1;
  bool bound_ = false;
  std::atomic<bool> stop_{false};
  std::mutex mu_;
  std::vector<Datagram> got_;
  std::thread rx_;
};

struct Cat062 {
  ax::cat062::Record rec;
  std::size_t datagram = 0;  // index of its datagram (or file block)
};

std::vector<Cat062> decode_all(const std::vector<std::vector<std::uint8_t>>& blocks, std::size_t& errors) {
  std::vector<Cat062> out;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const ax::DecodeResult r = ax::decode(blocks[i]);
    errors += r.errors.size();
    for (const auto& d : r.records)
      if (const auto* c = std::get_if<ax::cat062::Record>(&d.value)) out.push_back({*c, i});
  }
  return out;
}

double tod128(double t) { return std::round(std::fmod(t, 86400.0) * 128.0); }

/// For every track, the index of the record that represents it (time of day to its LSB, the
/// position to half an I105 LSB), each record used once; npos when none.
std::vector<std::size_t> match(const std::vector<FilteredTrack>& tracks, const std::vector<Cat062>& recs) {
  constexpr double kHalfLsb = 0.5 * 180.0 / 33554432.0 + 1e-9;
  std::multimap<double, std::size_t> by_time;
  for (std::size_t i = 0; i < recs.size(); ++i)
    if (recs[i].rec.time_of_track_s) by_time.emplace(std::round(*recs[i].rec.time_of_track_s * 128.0), i);
  std::vector<bool> used(recs.size(), false);
  std::vector<std::size_t> out(tracks.size(), std::string::npos);
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    const FilteredTrack& t = tracks[k];
    const auto [lo, hi] = by_time.equal_range(tod128(t.time));
    for (auto it = lo; it != hi; ++it) {
      const auto& p = recs[it->second].rec.position;
      if (used[it->second] || !p || std::abs(p->lat_deg - t.position.lat_deg) > kHalfLsb ||
          std::abs(p->lon_deg - t.position.lon_deg) > kHalfLsb)
        continue;
      used[it->second] = true;
      out[k] = it->second;
      break;
    }
  }
  return out;
}

/// tshark's reading (Wireshark's ASTERIX dissector) of each datagram: per frame, the fields
/// I040, I105 LAT/LON, I185 VX/VY and I380 ADR as tshark shows them ("" when absent).
std::vector<std::vector<std::string>> tshark_fields(const std::vector<std::vector<std::uint8_t>>& blocks,
                                                    const fs::path& dir, int* status) {
  std::vector<ax::UdpDatagram> dgs(blocks.size());
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    dgs[i].time = static_cast<double>(i);
    dgs[i].src_ip = 0x7F000001;
    dgs[i].dst_ip = 0x7F000001;
    dgs[i].src_port = dgs[i].dst_port = 8600;
    dgs[i].payload = blocks[i];
  }
  std::vector<std::uint8_t> pcap;
  EXPECT_FALSE(ax::write_pcap(dgs, pcap));
  const fs::path path = dir / "out.pcap", txt = dir / "tshark.txt";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(pcap.data()), static_cast<std::streamsize>(pcap.size()));
  const std::string cmd = "tshark -n -r '" + path.string() + "' -d 'udp.port==8600,asterix' -T fields -E separator=/t" +
                          " -e asterix.062_040_VALUE -e asterix.062_105_LAT -e asterix.062_105_LON -e asterix.062_185_VX" +
                          " -e asterix.062_185_VY -e asterix.062_380_ADR_VALUE > '" + txt.string() + "' 2>/dev/null";
  *status = std::system(cmd.c_str());
  std::vector<std::vector<std::string>> out;
  std::ifstream in(txt);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::size_t a = 0;
    for (std::size_t b; (b = line.find('\t', a)) != std::string::npos; a = b + 1) f.push_back(line.substr(a, b - a));
    f.push_back(line.substr(a));
    out.push_back(f);
  }
  return out;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace

TEST(AsterixOut, EveryFilteredTrackIsACat062RecordOnUdpAndInTheFile) {
  TestRun run("asterix-out", 170);
  const std::uint16_t port = 31170;
  const std::string scenario = std::string(RADREG_TEST_DATA) + "/scenarios/e2e-short.json";
  const Scenario sc = load_scenario(scenario);
  const SimOutput sim = simulate_file(sc);
  const auto& site = sc.radars.at(0).site;
  const std::string cfg = run.config(radar_json(1, site.lat_deg, site.lon_deg, site.height_m, sc.radars.at(0).scan_period_s));

  UdpCapture capture(port);
  ASSERT_TRUE(capture.bound()) << "cannot bind 127.0.0.1:" << port;
  Process daemon({kBin + "/daemon/radregd", "--config", cfg}, run.log("radregd"));
  ASSERT_TRUE(daemon.started());
  Probe probe(run.domain, run.profiles);
  ASSERT_TRUE(probe.wait_daemon(10s)) << "radregd not seen on DDS";
  const fs::path ast = run.dir / "tracks.ast", stats = run.dir / "out-stats.json";
  Process out(cat({kBin + "/tools/radreg-asterix-out", "--out-udp", "127.0.0.1:" + std::to_string(port), "--out-file",
                   ast.string(), "--sac", "25", "--sic", "200", "--service-id", "4", "--wait-writers", "1",
                   "--idle-exit", "3", "--stats-json", stats.string()},
                  run.dds_args()),
              run.log("out"));
  ASSERT_TRUE(Probe::eventually([&] { return read_text(run.log("out")).find("ready:") != std::string::npos; }, 20s))
      << read_text(run.log("out"));
  Process player(cat({kBin + "/tools/radreg-sim", "--scenario", scenario, "--speed", "100", "--wait-readers", "1"},
                     run.dds_args()),
                 run.log("sim"));
  ASSERT_EQ(player.wait_exit(120s), 0) << read_text(run.log("sim"));
  ASSERT_EQ(out.wait_exit(60s), 0) << read_text(run.log("out"));
  const std::size_t plots = sim.radars.at(0).plots.size();
  ASSERT_TRUE(Probe::eventually([&] { return probe.tracks().size() >= plots; }, 10s))
      << probe.tracks().size() << " of " << plots << " filtered states";
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait_exit(20s), 0);

  const std::vector<FilteredTrack> tracks = probe.tracks();
  const std::vector<SteadyTime> arrived = probe.track_arrivals();
  ASSERT_EQ(tracks.size(), plots);
  const std::vector<UdpCapture::Datagram> dgs = capture.take();
  std::vector<std::vector<std::uint8_t>> udp_blocks, file_blocks;
  for (const auto& d : dgs) udp_blocks.push_back(d.bytes);
  {
    std::ifstream in(ast, std::ios::binary);
    const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), {});
    const ax::BlockRecording rec = ax::parse_ast(file);
    EXPECT_FALSE(rec.error);
    for (const auto& b : rec.blocks) file_blocks.emplace_back(b.bytes.begin(), b.bytes.end());
  }
  std::size_t udp_errors = 0, file_errors = 0;
  const std::vector<Cat062> from_udp = decode_all(udp_blocks, udp_errors);
  const std::vector<Cat062> from_file = decode_all(file_blocks, file_errors);
  EXPECT_EQ(udp_errors, 0u);
  EXPECT_EQ(file_errors, 0u);
  // one record per update, one datagram (and one file block) per record
  EXPECT_EQ(dgs.size(), tracks.size());
  EXPECT_EQ(from_udp.size(), tracks.size());
  EXPECT_EQ(from_file.size(), tracks.size());

  // every FilteredTrack the probe saw is a record, with its values
  const std::vector<std::size_t> m = match(tracks, from_udp);
  const std::vector<std::size_t> mf = match(tracks, from_file);
  std::map<std::tuple<SensorId, TrackNumber, NumberOwner>, std::uint16_t> number_of;
  std::map<std::uint16_t, std::tuple<SensorId, TrackNumber, NumberOwner>> track_of;
  std::size_t missing = 0, with_address = 0;
  std::vector<double> latency_us;
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    const FilteredTrack& t = tracks[k];
    EXPECT_NE(mf[k], std::string::npos) << "track " << t.track_number << " at " << t.time << " not in the file";
    if (m[k] == std::string::npos) {
      if (++missing <= 10) ADD_FAILURE() << "track " << t.track_number << " at " << t.time << " not on UDP";
      continue;
    }
    const Cat062& c = from_udp[m[k]];
    const ax::cat062::Record& r = c.rec;
    EXPECT_EQ(r.data_source, (ax::DataSourceId{25, 200}));
    EXPECT_EQ(r.service_id, 4);
    ASSERT_TRUE(r.velocity && r.track_number && r.status && r.update_ages);
    const Eigen::Vector2d v = ax::velocity_at_target(t);
    EXPECT_NEAR(r.velocity->x, v.x(), 0.125 + 1e-9);
    EXPECT_NEAR(r.velocity->y, v.y(), 0.125 + 1e-9);
    // I040: one system track number per radreg track, and one track per number
    const auto key = std::make_tuple(t.sensor, t.track_number, t.number_owner);
    EXPECT_EQ(number_of.emplace(key, *r.track_number).first->second, *r.track_number) << t.track_number;
    EXPECT_TRUE(track_of.emplace(*r.track_number, key).first->second == key) << *r.track_number;
    if (t.associated || t.has_address) {
      ++with_address;
      ASSERT_TRUE(r.aircraft && r.aircraft->address);
      EXPECT_EQ(*r.aircraft->address, t.associated ? t.icao24 : t.address);
    } else {
      EXPECT_FALSE(r.aircraft);
    }
    latency_us.push_back(std::chrono::duration<double, std::micro>(dgs[c.datagram].at - arrived[k]).count());
  }
  EXPECT_EQ(missing, 0u);
  // a bijection: as many system track numbers as radreg tracks, each radar track among them
  std::set<std::tuple<SensorId, TrackNumber, NumberOwner>> keys;
  for (const auto& t : tracks) keys.insert({t.sensor, t.track_number, t.number_owner});
  EXPECT_EQ(number_of.size(), keys.size());
  EXPECT_EQ(track_of.size(), keys.size());
  std::set<TrackNumber> without_system_number;
  for (const auto& p : sim.radars.at(0).plots)
    if (!number_of.count({1u, p.plot.track_number, NumberOwner::kRadar})) without_system_number.insert(p.plot.track_number);
  EXPECT_TRUE(without_system_number.empty()) << without_system_number.size() << " radar tracks without a system track";
  std::cout << "[ latency  ] FilteredTrack -> CAT062 datagram (probe's sample arrival to the test's UDP receive, "
            << latency_us.size() << " records): p50 " << percentile(latency_us, 0.5) << " us, p99 "
            << percentile(latency_us, 0.99) << " us, max " << percentile(latency_us, 1.0) << " us; "
            << with_address << " records with an I380 address\n";
  // Wireshark's dissector reads every datagram as one CAT062 record with the values decoded here
  if (std::system("tshark -v > /dev/null 2>&1") == 0) {
    int status = -1;
    const auto ts = tshark_fields(udp_blocks, run.dir, &status);
    EXPECT_EQ(status, 0);
    ASSERT_EQ(ts.size(), from_udp.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < ts.size(); ++i) {
      const ax::cat062::Record& r = from_udp[i].rec;
      const auto& f = ts[i];
      auto same = [](const std::string& s, double v) { return !s.empty() && std::abs(std::strtod(s.c_str(), nullptr) - v) <= 1e-9 * std::max(1.0, std::abs(v)); };
      const bool ok = f.size() == 6 && same(f[0], *r.track_number) && same(f[1], r.position->lat_deg) &&
                      same(f[2], r.position->lon_deg) && same(f[3], r.velocity->x) && same(f[4], r.velocity->y) &&
                      (r.aircraft ? !f[5].empty() && std::strtoul(f[5].c_str(), nullptr, 0) == *r.aircraft->address : f[5].empty());
      if (!ok && ++differ <= 5) ADD_FAILURE() << "datagram " << i << ": tshark shows " << testing::PrintToString(f);
    }
    EXPECT_EQ(differ, 0u);
    std::cout << "[ tshark   ] " << ts.size() << " CAT062 datagrams of radreg-asterix-out read by tshark, " << differ
              << " differing\n";
  } else if (const char* allow = std::getenv("RADREG_ALLOW_NO_TSHARK"); allow && std::string(allow) == "1") {
    std::cout << "[ tshark   ] not installed: the output was not read by Wireshark's dissector (RADREG_ALLOW_NO_TSHARK=1)\n";
  } else {
    ADD_FAILURE() << "tshark (Debian package 'tshark') is needed to check the output against Wireshark's dissector";
  }
  std::ifstream sin(stats);
  const nlohmann::json st = nlohmann::json::parse(sin);
  EXPECT_EQ(st["counters"]["cat062.sent_udp"].get<std::size_t>(), tracks.size());
  EXPECT_EQ(st["counters"]["cat062.written_file"].get<std::size_t>(), tracks.size());
  std::cout << "[ latency  ] radreg-asterix-out's own: " << st["latency"].dump() << "\n";
  if (!HasFailure()) fs::remove_all(run.dir);
}
