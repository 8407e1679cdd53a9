#include "log.hpp"

namespace radreg::log {

void write(Level level, const std::string& msg) {
  // one fprintf per line: stderr is unbuffered, lines from threads do not interleave
  std::fprintf(stderr, "<%d>%s\n", static_cast<int>(level), msg.c_str());
}

void RateLimited::warn(const std::string& key, const std::string& msg) {
  const auto now = std::chrono::steady_clock::now();
  std::string summary;
  {
    std::lock_guard lk(mu_);
    Slot& s = slots_[key];
    if (now - s.start > period_) {
      if (s.suppressed > 0)
        summary = key + ": " + std::to_string(s.suppressed) + " more messages suppressed";
      s = Slot{now, 0, 0};
    }
    if (s.sent >= burst_) {
      ++s.suppressed;
      return;
    }
    ++s.sent;
  }
  if (!summary.empty()) write(kWarning, summary);
  write(kWarning, msg);
}

}  // namespace radreg::log
