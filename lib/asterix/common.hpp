// Value types shared by the ASTERIX categories, and unit constants.
//
// Conventions of lib/asterix value structs:
//   * Every item is a std::optional member: present in the record <=> has_value().
//   * Quantities are stored in the unit the item is transmitted in (NM, NM/s, FL, ft, deg, s,
//     m, m/s), as exact multiples of the item's LSB after decoding; accessors give SI units
//     (metres, m/s). Encoding rounds to the nearest LSB.
//   * Times of day are seconds since UTC midnight with no date (see time_of_day.hpp to turn
//     them into radreg::Time).
//   * Angles (azimuth, heading, track angle) are degrees clockwise from north in [0, 360).
//   * Flags are bool; enumerations and codes keep the raw bits (documented per field).
// Each item's layout (bits, signedness, LSB, unit, limits) is written once, as a table, in the
// category's .cpp file; the same table decodes and encodes it.
#pragma once

#include <cstdint>

namespace radreg::asterix {

inline constexpr double kMetresPerNm = 1852.0;       ///< international nautical mile, exact
inline constexpr double kMetresPerFoot = 0.3048;     ///< international foot, exact
inline constexpr double kFeetPerFlightLevel = 100.0; ///< FL is pressure altitude in 100 ft
inline constexpr double kSecondsPerDay = 86400.0;

/// I010 Data Source Identifier (all categories): System Area Code and System Identification Code.
struct DataSourceId {
  std::uint8_t sac = 0;
  std::uint8_t sic = 0;
  /// sac * 256 + sic: a convenient unique sensor key.
  std::uint32_t key() const { return (std::uint32_t{sac} << 8) | sic; }
  bool operator==(const DataSourceId&) const = default;
};

/// Measured position in slant polar co-ordinates (I048/040 LSB 1/256 NM, I001/040 LSB
/// 1/128 NM): the radar's own frame, centred on the antenna.
struct PolarPosition {
  double rho_nm = 0.0;     ///< slant range, NM
  double theta_deg = 0.0;  ///< azimuth, degrees clockwise from north, LSB 360/2^16, [0, 360)
  double rho_m() const { return rho_nm * kMetresPerNm; }  ///< slant range, metres
  bool operator==(const PolarPosition&) const = default;
};

/// Calculated position in the radar-local Cartesian plane, x east, y north, centred on the
/// radar (I048/042 LSB 1/128 NM, [-256, 256); I001/042 LSB 1/64 NM, [-512, 512)).
struct CartesianPosition {
  double x_nm = 0.0;
  double y_nm = 0.0;
  double x_m() const { return x_nm * kMetresPerNm; }
  double y_m() const { return y_nm * kMetresPerNm; }
  bool operator==(const CartesianPosition&) const = default;
};

/// Mode-3/A code in octal representation (I048/070, I001/070).
struct Mode3A {
  bool not_validated = false;  ///< V bit
  bool garbled = false;        ///< G bit
  bool not_extracted = false;  ///< L bit: code not extracted during the last scan (smoothed)
  std::uint16_t code = 0;      ///< 12 bits; printed in octal it gives the 4 squawk digits
  bool operator==(const Mode3A&) const = default;
};

/// Flight level (Mode C / Mode S altitude), binary (I048/090, I001/090).
struct FlightLevel {
  bool not_validated = false;  ///< V bit
  bool garbled = false;        ///< G bit
  double fl = 0.0;  ///< flight level (100 ft of pressure altitude), LSB 1/4 FL, two's complement
  double pressure_altitude_ft() const { return fl * kFeetPerFlightLevel; }
  double pressure_altitude_m() const { return fl * kFeetPerFlightLevel * kMetresPerFoot; }
  bool operator==(const FlightLevel&) const = default;
};

/// Calculated track velocity in polar co-ordinates (I048/200, I001/200).
struct PolarVelocity {
  double ground_speed_nm_s = 0.0;  ///< NM/s, LSB 2^-14 NM/s, [0, 4)
  double heading_deg = 0.0;        ///< degrees clockwise from north, LSB 360/2^16, [0, 360)
  double ground_speed_mps() const { return ground_speed_nm_s * kMetresPerNm; }
  double ground_speed_kt() const { return ground_speed_nm_s * 3600.0; }
  bool operator==(const PolarVelocity&) const = default;
};

}  // namespace radreg::asterix
