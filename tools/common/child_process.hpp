// A child process started from a tool or a test (radregd, radreg-sim, a benchmark partner):
// stdout and stderr to a log file, no inherited descriptors beyond them, an empty signal mask.
// The destructor kills a child still running.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace radreg {

class ChildProcess {
 public:
  /// Starts `argv[0]` (a path) with the arguments; see started().
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_path);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  bool running();
  void signal(int sig);
  /// Waits for the exit: its exit code, or -1 on timeout or death by a signal.
  int wait_exit(std::chrono::milliseconds timeout);
  /// SIGTERM, then SIGKILL after `timeout`. True when it exited by itself after SIGTERM.
  bool stop(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

}  // namespace radreg
