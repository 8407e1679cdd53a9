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
  kAddress,         ///< a Mode S / ICAO address that does not fit in 24 bits
  kField,           ///< an enumerated field with no defined meaning (e.g. the elevation source)
  kModeC,           ///< Mode C height outside the code's range (-1000 ft .. 126 750 ft)
  kVelocity,        ///< ADS-B velocity infinite or beyond any aircraft's (1500 m/s, 300 m/s up)
  kIntegrity,       ///< ADS-B NACp or NIC beyond their defined range (0..11)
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
    {Reject::kAddress, "address"},
    {Reject::kField, "field"},
    {Reject::kModeC, "mode_c"},
    {Reject::kVelocity, "velocity"},
    {Reject::kIntegrity, "integrity"},
};
static_assert(std::size(kRejectNames) == static_cast<std::size_t>(Reject::kCount));

inline std::string_view reject_name(Reject r) { return enum_name(kRejectNames, r); }

struct TimeWindow {
  double reference = 0.0;  ///< the time samples are compared with
  double max_future_s = 30.0;
  double max_past_s = 600.0;
};

/// Limits of what a sample can physically be (beyond them a value is corrupt or forged).
inline constexpr double kMinElevationDeg = -10.0;   ///< no ground radar sees an aircraft 10° below its horizon
inline constexpr double kModeCMinM = -1000.0 * 0.3048, kModeCMaxM = 126750.0 * 0.3048;  ///< ICAO Annex 10 code range
inline constexpr double kMaxGroundSpeedMps = 1500.0, kMaxVerticalRateMps = 300.0;
inline constexpr std::uint8_t kMaxNacp = 11, kMaxNic = 11;
inline constexpr std::uint32_t kMaxAddress = 0xFFFFFFu;

/// Checks of a radar plot's own fields (not its sensor or track).
Reject check_plot(const RadarPlot& p, const TimeWindow& w, double max_range_m);
/// Checks of an ADS-B report's own fields.
Reject check_adsb(const AdsbReport& a, const TimeWindow& w);

}  // namespace radreg
