#include "registration/track_clouds.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <utility>

namespace radreg {

std::vector<TrackCloud> group_by_track(std::span<const MatchedPair> pairs, std::size_t min_points) {
  std::map<std::pair<TrackNumber, Icao24>, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < pairs.size(); ++i)
    groups[{pairs[i].track_number, pairs[i].icao24}].push_back(i);
  std::vector<TrackCloud> out;
  out.reserve(groups.size());
  std::vector<double> ranges;
  for (auto& [key, idx] : groups) {
    if (idx.size() < min_points || idx.empty()) continue;
    TrackCloud c;
    c.track_number = key.first;
    c.icao24 = key.second;
    c.radar_enu_m.reserve(idx.size());
    c.adsb_enu_m.reserve(idx.size());
    ranges.clear();
    for (std::size_t i : idx) {
      c.radar_enu_m.push_back(polar_to_enu(pairs[i].radar));
      c.adsb_enu_m.push_back(pairs[i].adsb_enu_m);
      ranges.push_back(pairs[i].radar.range_m);
    }
    auto mid = ranges.begin() + static_cast<std::ptrdiff_t>(ranges.size() / 2);
    std::nth_element(ranges.begin(), mid, ranges.end());
    c.median_range_m = *mid;
    c.pair_index = std::move(idx);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace radreg
