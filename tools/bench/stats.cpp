#include "stats.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace radreg::bench {

double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
std::int64_t now_ns() { return Clock::now().time_since_epoch().count(); }
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Quantiles quantiles(std::vector<double> v) {
  Quantiles q;
  q.n = v.size();
  if (v.empty()) return q;
  std::sort(v.begin(), v.end());
  auto at = [&](double p) { return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))]; };
  q.p50 = at(0.5);
  q.p99 = at(0.99);
  q.max = v.back();
  return q;
}

std::string us(double x) {
  if (!std::isfinite(x)) return "-";
  std::ostringstream s;
  if (x >= 100000) s << std::fixed << std::setprecision(0) << x / 1000.0 << " ms";
  else if (x >= 10000) s << std::fixed << std::setprecision(1) << x / 1000.0 << " ms";
  else s << std::fixed << std::setprecision(0) << x << " us";
  return s.str();
}
std::string fmt(double x, int prec) {
  if (!std::isfinite(x)) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(prec) << x;
  return s.str();
}
std::string pad(const std::string& s, std::size_t w) { return s.size() >= w ? s + " " : s + std::string(w - s.size(), ' '); }
std::string rpad(const std::string& s, std::size_t w) { return s.size() >= w ? " " + s : std::string(w - s.size(), ' ') + s; }

}  // namespace radreg::bench
