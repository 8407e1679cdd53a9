// Logging to stderr in journald-friendly form: "<N>message" with N the syslog priority, so that
// journald (SyslogLevelPrefix=yes, the default) files each line under its level. Messages about
// bad input are rate-limited per key.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <unordered_map>

namespace radreg::log {

enum Level { kErr = 3, kWarning = 4, kNotice = 5, kInfo = 6, kDebug = 7 };

void write(Level level, const std::string& msg);
inline void err(const std::string& m) { write(kErr, m); }
inline void warn(const std::string& m) { write(kWarning, m); }
inline void notice(const std::string& m) { write(kNotice, m); }
inline void info(const std::string& m) { write(kInfo, m); }

/// At most `burst` messages per key in each `period`; the rest are counted and summarised.
class RateLimited {
 public:
  RateLimited(int burst, std::chrono::seconds period) : burst_(burst), period_(period) {}
  void warn(const std::string& key, const std::string& msg);

 private:
  struct Slot {
    std::chrono::steady_clock::time_point start{};
    int sent = 0;
    long suppressed = 0;
  };
  int burst_;
  std::chrono::seconds period_;
  std::mutex mu_;
  std::unordered_map<std::string, Slot> slots_;
};

}  // namespace radreg::log
