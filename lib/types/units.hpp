// Unit constants: the one place they are written. Names say what they convert, so a factor in
// the code reads as a unit, e.g. angle_deg * units::kRadPerDeg.
#pragma once

#include <numbers>

namespace radreg::units {

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
inline constexpr double kMetresPerFoot = 0.3048;
inline constexpr double kFeetPerFlightLevel = 100.0;
inline constexpr double kMetresPerNm = 1852.0;
inline constexpr double kMpsPerKnot = kMetresPerNm / 3600.0;

inline constexpr double deg2rad(double deg) { return deg * kRadPerDeg; }
inline constexpr double rad2deg(double rad) { return rad * kDegPerRad; }

}  // namespace radreg::units
