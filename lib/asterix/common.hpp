// Value types shared by the ASTERIX categories, and unit constants.
//
// Conventions of lib/asterix value structs:
//   * Every item is a std::optional member: present in the record <=> has_value().
//   * Quantities are stored in the unit the item is transmitted in (NM, NM/s, FL, ft, deg, s),
//     as exact multiples of the item's LSB after decoding; accessors give SI units (metres,
//     m/s). Encoding rounds to the nearest LSB.
//   * Times of day are seconds since UTC midnight with no date (see time_of_day.hpp to turn
//     them into radreg::Time).
//   * Angles (azimuth, heading, track angle) are degrees clockwise from north in [0, 360).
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

}  // namespace radreg::asterix
