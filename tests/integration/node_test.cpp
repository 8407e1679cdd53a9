// What radreg's participants put on the host: the profile file's default participant profile is
// applied (loopback only in tests), no Fast DDS data-sharing segments are left in /dev/shm.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <sched.h>
#include <dirent.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "harness.hpp"
#include "probe.hpp"

using namespace radreg;
using namespace radreg::test;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

/// Socket inodes held by a process (from /proc/PID/fd).
std::set<std::string> socket_inodes(pid_t pid) {
  std::set<std::string> out;
  const fs::path fd_dir = "/proc/" + std::to_string(pid) + "/fd";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fd_dir, ec)) {
    const std::string target = fs::read_symlink(e.path(), ec).string();
    if (target.rfind("socket:[", 0) == 0) out.insert(target.substr(8, target.size() - 9));
  }
  return out;
}

/// Local IPv4 addresses of the UDP sockets a process holds (/proc/net/udp: hex little-endian).
std::vector<std::string> udp_local_addresses(pid_t pid) {
  const auto inodes = socket_inodes(pid);
  std::vector<std::string> out;
  std::ifstream in("/proc/net/udp");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string sl, local, remote, st, queues, tr, retr, uid, timeout, inode;
    s >> sl >> local >> remote >> st >> queues >> tr >> retr >> uid >> timeout >> inode;
    if (!inodes.count(inode)) continue;
    in_addr a{};
    a.s_addr = static_cast<in_addr_t>(std::stoul(local.substr(0, 8), nullptr, 16));
    out.emplace_back(inet_ntoa(a));
  }
  return out;
}

bool has_udp6_socket(pid_t pid) {
  const auto inodes = socket_inodes(pid);
  std::ifstream in("/proc/net/udp6");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string f[10];
    for (auto& x : f) s >> x;
    if (inodes.count(f[9])) return true;
  }
  return false;
}

std::vector<std::string> datasharing_segments() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/dev/shm", ec))
    if (e.path().filename().string().rfind("fast_datasharing", 0) == 0) out.push_back(e.path().string());
  return out;
}

}  // namespace

TEST(Node, FindsTheDefaultParticipantProfileOfAFile) {
  EXPECT_EQ(radreg::dds::default_participant_profile(kSrc + "/config/fastdds-loopback.xml"), "radreg_loopback");
  EXPECT_EQ(radreg::dds::default_participant_profile(kSrc + "/config/fastdds-production.xml"), "radreg_production");
  const fs::path dir = fs::path(::testing::TempDir()) / ("radreg-node-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / "p.xml";
  // a commented-out default, attributes in either order, a non-default first
  std::ofstream(p) << "<dds><profiles>\n"
                      "<!-- <participant profile_name=\"old\" is_default_profile=\"true\"> -->\n"
                      "<participant profile_name=\"other\"><rtps/></participant>\n"
                      "<participant is_default_profile='true' profile_name='mine'><rtps/></participant>\n"
                      "</profiles></dds>\n";
  EXPECT_EQ(radreg::dds::default_participant_profile(p.string()), "mine");
  std::ofstream(p) << "<dds><profiles><participant profile_name=\"a\"><rtps/></participant></profiles></dds>\n";
  EXPECT_EQ(radreg::dds::default_participant_profile(p.string()), "");
  // a participant on such a file must name its profile: Fast DDS's built-in transports would
  // otherwise leave the host
  radreg::dds::NodeOptions o;
  o.domain_id = 165;
  o.profiles_file = p.string();
  EXPECT_THROW(radreg::dds::Node node(o), radreg::dds::DdsError);
  EXPECT_THROW(radreg::dds::default_participant_profile((dir / "missing.xml").string()), radreg::dds::DdsError);
  fs::remove_all(dir);
}

TEST(Node, RadregdOnTheLoopbackProfileStaysOnLoopbackAndLeavesNoDataSharingSegments) {
  TestRun run("node", 166);
  const auto before = datasharing_segments();
  const std::string cfg = run.config(radar_json(1, 47.482, 8.397, 866.0, 4.0));
  Process daemon({kBin + "/daemon/radregd", "--config", cfg}, run.log("radregd"));
  {
    Probe probe(run.domain, run.profiles);
    ASSERT_TRUE(probe.wait_daemon(30s));
    // samples flow both ways (so every endpoint has been used)
    RadarPlot p;
    p.sensor = 1;
    p.has_track_number = true;
    p.track_number = 7;
    p.polar = {50000, 10, 1};
    double t = 1.7e9;
    ASSERT_TRUE(Probe::eventually([&] {
      p.time = (t += 4.0);
      probe.publish(p);
      return !probe.tracks().empty();
    }, 30s));

    const auto addrs = udp_local_addresses(daemon.pid());
    ASSERT_FALSE(addrs.empty()) << "radregd holds no UDPv4 socket";
    for (const auto& a : addrs) EXPECT_EQ(a, "127.0.0.1") << "radregd bound a UDP socket outside loopback";
    EXPECT_FALSE(has_udp6_socket(daemon.pid()));
    const auto own = udp_local_addresses(getpid());
    ASSERT_FALSE(own.empty());
    for (const auto& a : own) EXPECT_EQ(a, "127.0.0.1") << "the probe bound a UDP socket outside loopback";
    EXPECT_EQ(datasharing_segments(), before) << "a data-sharing segment appeared in /dev/shm";
  }
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait_exit(10s), 0);
  EXPECT_EQ(datasharing_segments(), before);
}

namespace {
/// Scheduling policy and nice value of one thread, from /proc/PID/task/TID/stat (fields 19, 41).
std::pair<int, int> policy_and_nice(pid_t pid, const std::string& tid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + tid + "/stat");
  std::string line;
  std::getline(in, line);
  std::istringstream s(line.substr(line.rfind(')') + 2));  // after "pid (comm) "
  std::vector<std::string> f{"", "", ""};                  // fields 1-2 consumed above; index = field number
  for (std::string x; s >> x;) f.push_back(x);
  return {std::stoi(f.at(41)), std::stoi(f.at(19))};
}
}  // namespace

TEST(Node, UnderARealTimePolicyTheBiasWorkerRunsNormalAndNiced) {
  // radregd started as systemd's CPUSchedulingPolicy=fifo would: the DDS (hot path) threads keep
  // the policy, the bias worker leaves it and runs at nice +5
  if (std::system("chrt -f 1 true >/dev/null 2>&1") != 0) GTEST_SKIP() << "no permission for SCHED_FIFO here";
  TestRun run("rt", 167);
  const std::string cfg = run.config(radar_json(1, 47.482, 8.397, 866.0, 4.0));
  Process daemon({"/usr/bin/chrt", "-f", "10", kBin + "/daemon/radregd", "--config", cfg}, run.log("radregd"));
  Probe probe(run.domain, run.profiles);
  ASSERT_TRUE(probe.wait_daemon(30s));
  std::string worker;
  ASSERT_TRUE(Probe::eventually([&] {
    for (const auto& e : fs::directory_iterator("/proc/" + std::to_string(daemon.pid()) + "/task")) {
      std::ifstream c(e.path() / "comm");
      std::string name;
      std::getline(c, name);
      if (name == "radreg-worker") worker = e.path().filename().string();
    }
    return !worker.empty() && policy_and_nice(daemon.pid(), worker).second != 0;
  }, 30s)) << "no radreg-worker thread, or it kept nice 0";
  const auto [wpol, wnice] = policy_and_nice(daemon.pid(), worker);
  EXPECT_EQ(wpol, SCHED_OTHER);
  EXPECT_EQ(wnice, 5);
  const auto [mpol, mnice] = policy_and_nice(daemon.pid(), std::to_string(daemon.pid()));
  EXPECT_EQ(mpol, SCHED_FIFO);  // the rest of the process keeps the policy it was given
  EXPECT_EQ(mnice, 0);
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait_exit(10s), 0);
}
