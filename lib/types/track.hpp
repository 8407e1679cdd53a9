// The output value type: one corrected, filtered radar track state.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "types/samples.hpp"

namespace radreg {

/// Whose number a track carries: the radar's own (from its plots), or radreg's (radreg tracked
/// plots without a number, or kept one number for an aircraft the radar renumbered).
enum class NumberOwner : std::uint8_t { kRadar = 0, kRadreg = 1 };

struct FilteredTrack {
  SensorId sensor = 0;
  TrackNumber track_number = 0;
  NumberOwner number_owner = NumberOwner::kRadar;
  Time time = 0.0;                   ///< time of the state (corrected measurement time)
  Geodetic position;                 ///< WGS-84 position of the filtered state
  Eigen::Vector3d enu_m = Eigen::Vector3d::Zero();      ///< radar ENU position, m
  Eigen::Vector3d vel_enu_mps = Eigen::Vector3d::Zero(); ///< radar ENU velocity, m/s
  Eigen::Matrix<double, 6, 6> cov = Eigen::Matrix<double, 6, 6>::Zero(); ///< [e n u ve vn vu]
  Polar polar;                       ///< filtered position as a corrected polar measurement
  bool has_address = false;          ///< a Mode S address was seen on the track's plots
  Icao24 address = 0;
  bool associated = false;
  Icao24 icao24 = 0;                 ///< associated ADS-B flight, if associated
  std::uint32_t bias_version = 0;    ///< version of the bias applied (0 = none)
};

}  // namespace radreg
