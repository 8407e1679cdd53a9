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

}  // namespace radreg::asterix
