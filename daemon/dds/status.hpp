// Reading radregd's counters off a DaemonStatus sample by their enum (counters.hpp), for the
// programs that watch a daemon (radreg-mon, radreg-bench, the test probe): a renamed counter then
// fails to compile instead of silently reading 0.
#pragma once

#include <cstdint>
#include <optional>

#include "counters.hpp"
#include "radreg.h"

namespace radreg::dds {

/// The value of counter `c` in `status`, or nullopt when the sample does not carry it.
inline std::optional<std::uint64_t> find_counter(const msg::DaemonStatus& status, Counter c) {
  const std::string_view name = counter_name(c);
  for (const auto& x : status.counters())
    if (x.name().to_string() == name) return x.value();
  return std::nullopt;
}

/// True when `name` (a counter name on the topic) is one of the "received" counters (every
/// sample that reached radregd, whatever became of it).
inline bool is_received_counter(std::string_view name) {
  return name == counter_name(Counter::kPlotReceived) || name == counter_name(Counter::kAdsbReceived);
}

}  // namespace radreg::dds
