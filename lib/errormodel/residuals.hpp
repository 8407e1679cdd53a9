// Measurement residuals of a radar against ADS-B (method.md §1.3): the synced ADS-B position of
// each matched pair converted into the radar's polar frame, and radar minus ADS-B in range,
// azimuth and elevation. Signs: residual = radar - ADS-B; azimuth wrapped into [-180, 180) deg.
#pragma once

#include <span>
#include <vector>

#include "types/pairs.hpp"
#include "types/samples.hpp"

namespace radreg {

struct PolarResidual {
  SensorId sensor = 0;
  TrackNumber track_number = 0;
  Icao24 icao24 = 0;
  Time time = 0.0;             ///< the radar plot's time
  Polar adsb;                  ///< the synced ADS-B position in the radar's polar frame
  double range_m = 0.0;        ///< radar - ADS-B slant range, m
  double azimuth_deg = 0.0;    ///< radar - ADS-B azimuth, deg, wrapped into [-180, 180)
  double elevation_deg = 0.0;  ///< radar - ADS-B elevation, deg
};

/// Residual of one matched pair.
PolarResidual residual(const MatchedPair& pair);
/// Residuals of many pairs, same order.
std::vector<PolarResidual> residuals(std::span<const MatchedPair> pairs);

enum class ResidualComponent { kRange, kAzimuth, kElevation };
/// One component of the residuals (m for range, deg for the angles), e.g. for a mixture fit.
std::vector<double> component(std::span<const PolarResidual> r, ResidualComponent which);

}  // namespace radreg
