#include "asterix/time_of_day.hpp"

#include <cmath>

#include "asterix/common.hpp"

namespace radreg::asterix {

Time utc_midnight(Time t) { return std::floor(t / kSecondsPerDay) * kSecondsPerDay; }

Time resolve_time_of_day(double tod_s, Time reference) {
  if (!std::isfinite(tod_s) || !std::isfinite(reference)) return kNaN;
  Time t = utc_midnight(reference) + tod_s;
  // Bring t into [reference - 12 h, reference + 12 h).
  const double half = kSecondsPerDay / 2.0;
  const double k = std::floor((t - reference + half) / kSecondsPerDay);
  t -= k * kSecondsPerDay;
  return t;
}

}  // namespace radreg::asterix
