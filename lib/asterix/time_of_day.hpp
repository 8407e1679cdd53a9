// ASTERIX times are "time of day": seconds since the last UTC midnight, with no date. These
// helpers attach a date by choosing the instant nearest a reference time (the capture time, the
// receiving host's clock, or the previous report), which also handles midnight rollover.
#pragma once

#include "types/samples.hpp"

namespace radreg::asterix {

/// UTC midnight (radreg::Time) that starts the UTC day containing t.
Time utc_midnight(Time t);

/// The instant whose UTC time of day is `tod_s` and which lies nearest to `reference`, i.e.
/// within [reference - 12 h, reference + 12 h). Example: tod 86399.5 with a reference 10 s after
/// midnight gives the instant 10.5 s before that midnight. `tod_s` may be any finite value (it
/// is used as an offset from a midnight); a non-finite input gives NaN.
Time resolve_time_of_day(double tod_s, Time reference);

/// Period of a truncated time of day (I001/141): the time of day modulo 512 s.
inline constexpr double kTruncatedTimeOfDayPeriod = 512.0;

/// The instant nearest to `reference` whose UTC time of day, modulo 512 s, is `truncated_s`
/// (CAT001 I141). Correct when the reference is within +-256 s of the true time. The time of
/// day restarts at midnight (86400 is not a multiple of 512), so the candidates on the days
/// before, of and after the reference are all considered. Non-finite input, or `truncated_s`
/// outside [0, 512): NaN.
Time resolve_truncated_time_of_day(double truncated_s, Time reference);

}  // namespace radreg::asterix
