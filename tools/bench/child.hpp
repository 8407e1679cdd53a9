// radreg-bench's child processes (radregd runs, the ping-pong partner): killed with the bench on
// SIGINT/SIGTERM; and their memory.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <string>
#include <vector>

#include "common/child_process.hpp"

namespace radreg::bench {

/// Something failed: keep the temporary folder.
extern std::atomic<bool> g_problem;

/// A child process of the bench, killed with it on SIGINT/SIGTERM (install_signal_handlers()).
class Child : public ChildProcess {
 public:
  Child(const std::vector<std::string>& argv, const std::string& log_path);
  ~Child();
  bool stop(std::chrono::milliseconds timeout = std::chrono::seconds(20)) { return ChildProcess::stop(timeout); }
};

/// SIGINT/SIGTERM kill every Child, then the bench; SIGPIPE is ignored.
void install_signal_handlers();

struct ProcMem {
  double hwm_mb = 0, rss_mb = 0;
};
/// VmHWM (peak RSS) and VmRSS of a process, MiB.
ProcMem proc_mem(pid_t pid);

}  // namespace radreg::bench
