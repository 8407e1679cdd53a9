// radreg-bench's clocks, statistics and table formatting.
#pragma once

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace radreg::bench {

using Clock = std::chrono::steady_clock;

double wall_now();
std::int64_t now_ns();
double seconds_since(Clock::time_point t);

struct Quantiles {
  std::size_t n = 0;
  double p50 = NAN, p99 = NAN, max = NAN;
};
Quantiles quantiles(std::vector<double> v);

/// Microseconds as "123 us", "12.3 ms", "123 ms"; "-" when not finite.
std::string us(double x);
std::string fmt(double x, int prec = 1);
/// Left- and right-aligned columns of width w.
std::string pad(const std::string& s, std::size_t w);
std::string rpad(const std::string& s, std::size_t w);

}  // namespace radreg::bench
