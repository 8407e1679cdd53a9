// Run-time input checks: a sample that fails is counted under its reason and dropped.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "types/enum_names.hpp"
#include "types/samples.hpp"

namespace radreg {

enum class Reject : std::uint8_t {
  kNone = 0,
  kNonFinite,       ///< NaN or infinite field
  kRange,           ///< range <= 0 or beyond the configured maximum
  kAzimuth,         ///< azimuth outside [0, 360)
  kElevation,       ///< elevation outside [-90, 90]
  kPosition,        ///< latitude/longitude/height out of range (ADS-B)
  kTimeFuture,      ///< time beyond the reference + max_future_s
  kTimePast,        ///< time before the reference - max_past_s
  kUnknownSensor,   ///< sensor id not in the config
  kOutOfOrder,      ///< older than the track's last update
  kNoTrackNumber,   ///< plot with no radar track number (radreg's own initiation not enabled)
  kCount
};

inline constexpr EnumName<Reject> kRejectNames[] = {
    {Reject::kNone, "none"},
    {Reject::kNonFinite, "non_finite"},
    {Reject::kRange, "range"},
    {Reject::kAzimuth, "azimuth"},
    {Reject::kElevation, "elevation"},
    {Reject::kPosition, "position"},
    {Reject::kTimeFuture, "time_future"},
    {Reject::kTimePast, "time_past"},
    {Reject::kUnknownSensor, "unknown_sensor"},
    {Reject::kOutOfOrder, "out_of_order"},
    {Reject::kNoTrackNumber, "no_track_number"},
};
static_assert(std::size(kRejectNames) == static_cast<std::size_t>(Reject::kCount));

inline std::string_view reject_name(Reject r) { return enum_name(kRejectNames, r); }

struct TimeWindow {
  double reference = 0.0;  ///< the time samples are compared with
  double max_future_s = 30.0;
  double max_past_s = 600.0;
};

/// Checks of a radar plot's own fields (not its sensor or track).
Reject check_plot(const RadarPlot& p, const TimeWindow& w, double max_range_m);
/// Checks of an ADS-B report's own fields.
Reject check_adsb(const AdsbReport& a, const TimeWindow& w);

}  // namespace radreg
