// radreg-bench: end-to-end measurements of radreg on this machine, printed as one table.
//   dds        bare DDS round trip: RadarPlot ping-pong with a child `radreg-bench --pong` process
//   daemon     radregd in the loop: plot published -> its FilteredTrack received, at paced rates,
//              with ADS-B for a subset of the tracks so that association and the bias worker run
//   throughput the highest paced plot rate radregd keeps with nothing lost and no growing latency
//   memory     peak RSS of radregd with 4000 tracks over 10 radars and a full sliding window
//   lib        the lib/ micro-benchmarks (bench_* programs of the build directory)
// Everything runs over the loopback profile (config/fastdds-loopback.xml) on its own DDS domain,
// with one DDS participant in this process (bench_node.hpp). The traffic is lib/sim's
// (traffic.hpp). One file per section (section_*.cpp, sections.hpp), on shared pieces: the
// options, child processes (child.hpp), the track matcher, the radregd runs (daemon_run.hpp).
// Not a test: no assertions, no ctest. See README.md "Benchmarks".
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "common/args.hpp"
#include "sections.hpp"

using namespace radreg;
using namespace radreg::bench;
namespace fs = std::filesystem;

namespace {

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

std::string source_dir_of(const std::string& build_dir) {
  std::ifstream in(fs::path(build_dir) / "CMakeCache.txt");
  std::string line;
  const std::string key = "CMAKE_HOME_DIRECTORY:INTERNAL=";
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return line.substr(key.size());
  return "";
}

/// The loopback profile: --profiles, else the source tree's, else the installed one ("": none).
std::string find_profiles(const Options& opt) {
  if (!opt.profiles.empty()) return fs::exists(opt.profiles) ? fs::absolute(opt.profiles).string() : "";
  const std::string src = source_dir_of(opt.build_dir);
  if (!src.empty() && fs::exists(fs::path(src) / "config" / "fastdds-loopback.xml"))
    return (fs::path(src) / "config" / "fastdds-loopback.xml").string();
  if (fs::exists("/etc/radreg/fastdds-loopback.xml")) return "/etc/radreg/fastdds-loopback.xml";
  return "";
}

int run_sections(Env& env) {
  const Options& opt = env.opt;
  const auto want = [&](const char* s) { return opt.only.empty() || opt.only == s; };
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
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "radreg-bench: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (const int rc = parse_command_line("radreg-bench", usage, [&] { return parse_options(argc, argv); }, opt); rc >= 0)
    return rc;
  setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  const fs::path self = fs::read_symlink("/proc/self/exe");
  if (opt.build_dir.empty()) opt.build_dir = self.parent_path().parent_path().string();
  opt.profiles = find_profiles(opt);
  if (opt.profiles.empty()) {
    std::cerr << "radreg-bench: no loopback profile found (use --profiles)\n";
    return 2;
  }
  if (opt.pong) {
    try {
      return run_pong(opt);
    } catch (const std::exception& e) {
      std::cerr << "radreg-bench --pong: " << e.what() << "\n";
      return 1;
    }
  }
  prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0);  // precise pacing
  install_signal_handlers();

  Env env;
  env.opt = opt;
  env.radregd = (fs::path(opt.build_dir) / "daemon" / "radregd").string();
  env.tmp = fs::temp_directory_path() / ("radreg-bench-" + std::to_string(getpid()));
  fs::create_directories(env.tmp);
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

  const int rc = run_sections(env);
  std::cout << "\n(total " << fmt(seconds_since(t_start), 0) << " s";
  const bool keep = opt.keep || rc != 0 || g_problem;
  if (keep) std::cout << "; configs and logs in " << env.tmp.string();
  std::cout << ")\n";
  if (!keep) fs::remove_all(env.tmp);
  return rc;
}
