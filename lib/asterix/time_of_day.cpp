#include "asterix/time_of_day.hpp"

#include <algorithm>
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

Time resolve_truncated_time_of_day(double truncated_s, Time reference) {
  if (!std::isfinite(truncated_s) || !std::isfinite(reference) || truncated_s < 0.0 ||
      truncated_s >= kTruncatedTimeOfDayPeriod)
    return kNaN;
  // On each day, the times of day with that remainder are truncated_s + k x 512, k = 0 .. kmax.
  const double kmax = std::floor((kSecondsPerDay - truncated_s) / kTruncatedTimeOfDayPeriod - 1e-12);
  Time best = kNaN;
  for (int day = -1; day <= 1; ++day) {
    const Time midnight = utc_midnight(reference) + day * kSecondsPerDay;
    const double k =
        std::clamp(std::round((reference - midnight - truncated_s) / kTruncatedTimeOfDayPeriod), 0.0, kmax);
    const Time t = midnight + truncated_s + k * kTruncatedTimeOfDayPeriod;
    if (std::isnan(best) || std::abs(t - reference) < std::abs(best - reference)) best = t;
  }
  return best;
}

}  // namespace radreg::asterix
