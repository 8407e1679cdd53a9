// Matched pairs grouped into per-track point clouds: for each (radar track, ADS-B flight) pair,
// the radar's measured positions (source cloud) and the synced ADS-B positions (target cloud),
// both in the radar's ENU frame, index-aligned (point i of both clouds is the same plot time).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "geo/frames.hpp"
#include "types/pairs.hpp"

namespace radreg {

struct TrackCloud {
  TrackNumber track_number = 0;
  Icao24 icao24 = 0;
  std::vector<std::size_t> pair_index;  ///< index of each point's pair in the input span
  std::vector<Vec3> radar_enu_m;        ///< polar_to_enu(pair.radar): biased, noisy (source)
  std::vector<Vec3> adsb_enu_m;         ///< pair.adsb_enu_m (target, reference)
  double median_range_m = 0.0;          ///< median slant range of the radar plots
};

/// Groups pairs by (track_number, icao24), in that key order, points in input order; drops
/// groups with fewer than `min_points` points.
std::vector<TrackCloud> group_by_track(std::span<const MatchedPair> pairs,
                                       std::size_t min_points = 1);

}  // namespace radreg
