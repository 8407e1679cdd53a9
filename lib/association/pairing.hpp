// Glue between association and registration: which flight a radar track was associated with at
// a given time (from the Associator's events), and the MatchedPairs (associated radar plots +
// ADS-B synced to the plot times) of a time window. The Associator emits pairs as it goes
// (Associator::take_matched_pairs); this is the same product, rebuilt for any window from stored
// plots, events and ADS-B history (offline registration, evaluation, replay).
#pragma once

#include <map>
#include <optional>
#include <span>
#include <vector>

#include "association/associator.hpp"
#include "sync/adsb_history.hpp"
#include "types/pairs.hpp"

namespace radreg {

/// Association intervals per radar track, built from AssociationEvents in the order they were
/// emitted. A kStarted event at t0 and the following kEnded at t1 give the interval [t0, t1):
/// the plot that started an association is associated, the plot that ended it is not.
class AssociationTimeline {
 public:
  struct Interval {
    Icao24 icao24 = 0;
    Time begin = 0.0;
    Time end = std::numeric_limits<double>::infinity();  ///< +inf while still associated
  };

  void apply(const AssociationEvent& e);
  void apply(std::span<const AssociationEvent> events);

  /// Flight associated with `track` at time t, if any.
  std::optional<Icao24> flight_at(TrackNumber track, Time t) const;
  /// Intervals of one track in time order (empty when never associated).
  const std::vector<Interval>& intervals(TrackNumber track) const;
  /// Tracks that were ever associated, sorted.
  std::vector<TrackNumber> tracks() const;

 private:
  std::map<TrackNumber, std::vector<Interval>> by_track_;
};

/// Matched pairs for the plots with t0 <= time <= t1 whose track is associated at the plot's
/// time, with the flight's ADS-B synced to the plot time by `adsb` (plots whose time the ADS-B
/// does not cover are skipped). Output in (time, track) order.
std::vector<MatchedPair> matched_pairs(std::span<const RadarPlot> plots,
                                       const AssociationTimeline& timeline,
                                       const AdsbHistory& adsb, Time t0, Time t1);

}  // namespace radreg
