#include "child.hpp"

#include <signal.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <mutex>

namespace radreg::bench {

std::atomic<bool> g_problem{false};

namespace {
std::mutex g_children_mu;
std::vector<pid_t> g_children;  ///< killed on SIGINT/SIGTERM of the bench

void on_fatal_signal(int sig) {
  // async-signal-safe: kill the children we started (by pid), then die
  for (pid_t p : g_children) kill(p, SIGKILL);
  signal(sig, SIG_DFL);
  raise(sig);
}
}  // namespace

Child::Child(const std::vector<std::string>& argv, const std::string& log_path) : ChildProcess(argv, log_path) {
  if (pid() > 0) {
    std::lock_guard lk(g_children_mu);
    g_children.push_back(pid());
  }
}

Child::~Child() {
  std::lock_guard lk(g_children_mu);
  g_children.erase(std::remove(g_children.begin(), g_children.end(), pid()), g_children.end());
}

void install_signal_handlers() {
  signal(SIGINT, on_fatal_signal);
  signal(SIGTERM, on_fatal_signal);
  signal(SIGPIPE, SIG_IGN);
}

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

}  // namespace radreg::bench
