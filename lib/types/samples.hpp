// Value types for the samples radreg consumes and produces.
//
// Conventions used everywhere in radreg (lib/, daemon/, tools/):
//   * Time: one representation, `Time` = seconds since the Unix epoch, UTC, POSIX (no leap
//     seconds), as a double (resolution ~0.3 µs at today's epoch: far below any radar's).
//   * Geodetic positions: WGS-84 latitude/longitude in degrees (north/east positive), height in
//     metres above the WGS-84 ellipsoid (geometric), unless a name says "baro".
//   * Local frame: a radar-centred east-north-up (ENU) Cartesian frame, origin at the antenna, axes
//     along the local geodetic east, north and ellipsoid normal at the site. Metres.
//   * Polar measurements: slant range in metres; azimuth in degrees from true (geodetic) north,
//     clockwise, in [0, 360); elevation in degrees above the local horizontal plane of the site
//     (the ENU x-y plane), positive up. Straight-line geometry (no refraction model).
#pragma once

#include <cstdint>
#include <limits>
#include <string>

namespace radreg {

/// Seconds since 1970-01-01T00:00:00Z (POSIX, UTC). The one time type of radreg.
using Time = double;

using SensorId = std::uint32_t;
using TrackNumber = std::uint32_t;
/// 24-bit ICAO aircraft address (Mode S / ADS-B), stored in the low 24 bits.
using Icao24 = std::uint32_t;

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// WGS-84 geodetic position.
struct Geodetic {
  double lat_deg = 0.0;  ///< latitude, degrees, north positive
  double lon_deg = 0.0;  ///< longitude, degrees, east positive
  double height_m = 0.0; ///< height above the WGS-84 ellipsoid, metres
  bool operator==(const Geodetic&) const = default;
};

/// A radar measurement in the radar's own polar frame (see the conventions above).
struct Polar {
  double range_m = 0.0;       ///< slant range, metres, > 0
  double azimuth_deg = 0.0;   ///< from true north, clockwise, [0, 360)
  double elevation_deg = 0.0; ///< above the site's local horizontal, degrees, (-90, 90)
};

/// Where a plot's elevation comes from. Only a measured elevation is a measurement of the
/// radar's; a derived one is an estimate from a height (e.g. Mode C), and `kNone` means the
/// elevation field carries nothing (a 2-D radar with no height information).
enum class ElevationSource : std::uint8_t {
  kMeasured = 0,     ///< measured by a 3-D radar (or its measured 3-D height, CAT048 I110)
  kFromModeC = 1,    ///< derived from the Mode C pressure altitude (2-D radar): approximate
  kNone = 2,         ///< no elevation (2-D radar, no height): the field is meaningless
};

/// One radar plot (a detection, possibly already tracked by the radar's own tracker).
struct RadarPlot {
  SensorId sensor = 0;
  bool has_track_number = false; ///< false for raw plots with no radar track
  TrackNumber track_number = 0;  ///< radar's own track number, meaningful when has_track_number
  Time time = 0.0;               ///< measurement time (the radar's time stamp)
  Polar polar;                   ///< measured range/azimuth/elevation
  ElevationSource elevation_source = ElevationSource::kMeasured;  ///< what polar.elevation_deg is
  bool has_address = false;
  Icao24 address = 0;            ///< Mode S 24-bit aircraft address, meaningful when has_address
  bool has_mode_c = false;
  double mode_c_height_m = kNaN; ///< Mode C barometric (pressure) altitude, metres (FL × 30.48)
  bool has_mode_3a = false;
  std::uint16_t mode_3a = 0;     ///< Mode 3/A code, 12 bits (4 octal digits)
};

/// One ADS-B report (position from GNSS, broadcast by the aircraft).
struct AdsbReport {
  Icao24 icao24 = 0;
  std::string callsign;          ///< up to 8 characters, trailing spaces removed
  Time time = 0.0;               ///< time of applicability of the position
  Geodetic position;             ///< WGS-84, height = geometric (GNSS) height above the ellipsoid
  double baro_height_m = kNaN;   ///< barometric altitude, metres, NaN when not reported
  double vel_east_mps = kNaN;    ///< ground velocity east, m/s, NaN when not reported
  double vel_north_mps = kNaN;   ///< ground velocity north, m/s
  double vel_up_mps = kNaN;      ///< vertical rate, m/s, up positive
  std::uint8_t nacp = 0;         ///< navigation accuracy category for position (0 = unknown)
  std::uint8_t nic = 0;          ///< navigation integrity category (0 = unknown)
};

}  // namespace radreg
