// The tracker of one radar (Stone Soup's vocabulary): it holds the tracks, and for every plot an
// initiator decides whether the plot starts a track, a filter (tracking/filter.hpp) updates it,
// and a deleter removes tracks that are no longer fed. radregd's engine and radreg-eval drive it.
//
// Components:
//   * initiator — RadarNumberInitiator: a plot carrying the radar's own track number belongs to
//     the track of that number; the first plot of a number starts it at once (the radar's tracker
//     has initiated it already), and so does the first plot after the track timed out;
//   * filter    — one TrackFilter per track, the configured model;
//   * deleter   — TimeoutDeleter: a track not updated for track_timeout_s of data time is deleted
//     (the sweep is amortised: once per timeout of data time).
// Time rules: a plot not newer than its track's state is rejected (kOutOfOrder), the track is
// untouched. Memory: one filter per live track; deleted tracks are reported (take_deleted) so the
// output side can dispose of them.
#pragma once

#include <unordered_map>
#include <vector>

#include "tracking/filter.hpp"
#include "tracking/measurement.hpp"
#include "types/samples.hpp"

namespace radreg {

/// Deletes a track that has not been updated for `timeout_s` (data time).
class TimeoutDeleter {
 public:
  explicit TimeoutDeleter(double timeout_s) : timeout_(timeout_s) {}
  bool deletes(Time last_update, Time now) const { return now - last_update > timeout_; }
  double timeout_s() const { return timeout_; }

 private:
  double timeout_;
};

/// A plot with a radar track number belongs to that number's track: a new number, or a number
/// whose track went silent for longer than the deleter's timeout, starts (restarts) it.
class RadarNumberInitiator {
 public:
  explicit RadarNumberInitiator(const TimeoutDeleter& deleter) : deleter_(deleter) {}
  /// The plot at `now` (re)starts the track last updated at `last_update` (never updated: true).
  bool starts(bool initialized, Time last_update, Time now) const {
    return !initialized || deleter_.deletes(last_update, now);
  }

 private:
  TimeoutDeleter deleter_;
};

struct TrackerConfig {
  FilterSettings filter;          ///< the filter of every track
  double track_timeout_s = 60.0;  ///< TimeoutDeleter
};

struct Track {
  TrackNumber number = 0;
  TrackFilter filter;
  Time last_update = 0.0;         ///< data time of the last plot that updated it
};

enum class TrackOutcome {
  kUpdated,     ///< the plot updated its track
  kStarted,     ///< the plot started (or restarted after a timeout) its track
  kOutOfOrder,  ///< rejected: not newer than the track's state
};

struct TrackUpdate {
  TrackOutcome outcome = TrackOutcome::kOutOfOrder;
  const Track* track = nullptr;   ///< the track (valid until the next call), nullptr if rejected
};

class Tracker {
 public:
  explicit Tracker(const TrackerConfig& cfg);

  /// A plot carrying the radar's track number `number`, bias already removed.
  TrackUpdate on_numbered(TrackNumber number, const Measurement& m);

  std::size_t size() const { return tracks_.size(); }
  const Track* find(TrackNumber number) const;
  /// Numbers of the tracks deleted since the last call.
  std::vector<TrackNumber> take_deleted();
  /// Calls fn(number) for each track deleted since the last call, then forgets them (keeps the
  /// list's capacity: no allocation in steady state).
  template <class F>
  void drain_deleted(F&& fn) {
    for (TrackNumber n : deleted_) fn(n);
    deleted_.clear();
  }
  const TrackerConfig& config() const { return cfg_; }

 private:
  void sweep(Time now);

  TrackerConfig cfg_;
  TimeoutDeleter deleter_;
  RadarNumberInitiator initiator_;
  std::unordered_map<TrackNumber, Track> tracks_;
  std::vector<TrackNumber> deleted_;
  Time last_sweep_ = 0.0;
};

}  // namespace radreg
