// A radar plot paired with the ADS-B position of the flight it is associated with, synced to the
// plot's time. Produced by association + time sync, consumed by the error model and registration.
#pragma once

#include <Eigen/Core>

#include "types/samples.hpp"

namespace radreg {

struct MatchedPair {
  SensorId sensor = 0;
  TrackNumber track_number = 0;   ///< radar track (radar's own number or radreg's)
  Icao24 icao24 = 0;              ///< associated ADS-B flight
  Time time = 0.0;                ///< the radar plot's reported time
  Polar radar;                    ///< the radar's measurement (biased, noisy)
  Eigen::Vector3d adsb_enu_m = Eigen::Vector3d::Zero();      ///< ADS-B at `time`, radar ENU, m
  Eigen::Vector3d adsb_vel_enu_mps = Eigen::Vector3d::Zero(); ///< ADS-B velocity at `time`, ENU, m/s
};

}  // namespace radreg
