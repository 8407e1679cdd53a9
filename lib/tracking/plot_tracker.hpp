// Tracking of plots that carry no radar track number: associates each plot with a track (or
// starts one), confirms tracks by M-of-N (tracking/initiator.hpp), deletes them after misses
// (tracking/deleter.hpp), and gives confirmed tracks radreg's own track numbers.
//
// Plot by plot, in time order, as a rotating radar delivers them (each target is seen once per
// scan, at a time that depends on its azimuth):
//   1. advance(t): every track whose deadline has passed records a miss (deadline = last hit +
//      scan_period·(1 + miss_slack), then + scan_period per further miss); failed tentative tracks
//      and confirmed tracks the deleter condemns are removed.
//   2. gate: the plot's NIS (3 dof) against each track's CV prediction to t (tracking/kalman.hpp,
//      converted measurement) must be ≤ gate_nis. A track with only one plot predicts with
//      velocity 0 and σ_v = filter.init_speed_sigma_mps, so its gate covers any plausible speed.
//   3. choose: the gated *open* confirmed track of smallest NIS; else the gated open tentative track
//      of smallest NIS. A track is open when its last hit is at least
//      scan_period·duplicate_fraction old (one plot per track per scan).
//   4. no open track gates: if a track hit within that window gates, the plot is a duplicate
//      (split plot, second detection) and is dropped; otherwise it starts a tentative track.
// Track numbers: assigned at confirmation, increasing from first_track_number (0 is never used;
// wraps past 2³²−1 to 1). Known limits: greedy nearest-neighbour per plot (no global
// assignment), a new target within the gate of a track hit in the same scan is taken for a
// duplicate until they separate, O(number of tracks) per plot.
#pragma once

#include <cstdint>
#include <vector>

#include "tracking/deleter.hpp"
#include "tracking/initiator.hpp"
#include "tracking/kalman.hpp"
#include "types/samples.hpp"

namespace radreg {

struct PlotTrackerConfig {
  MofNConfig confirm{2, 3};
  DeleterConfig deleter{3, 0.0};
  /// Per-track CV filter. The initial velocity σ's set the gate for a track's second plot
  /// (4σ at the default gate: 400 m/s horizontal, 40 m/s vertical).
  CvConfig filter{1.0, 0.1, 100.0, 10.0};
  double scan_period_s = 4.0;       ///< radar revolution period, seconds
  double miss_slack = 0.5;          ///< fraction of a period a plot may be late before a miss
  double duplicate_fraction = 0.5;  ///< a track takes at most one plot per this fraction of a period
  double gate_nis = 16.27;          ///< χ²(3) at 99.9 %
  TrackNumber first_track_number = 1;
};

enum class TrackStatus { kTentative, kConfirmed };

struct ManagedTrack {
  std::uint64_t id = 0;      ///< internal, unique within one PlotTracker
  TrackNumber number = 0;    ///< radreg track number, 0 while tentative
  TrackStatus status = TrackStatus::kTentative;
  CvFilter filter;
  HitHistory history;
  Time first_hit = 0.0;
  Time last_hit = 0.0;
  Time deadline = 0.0;       ///< the next miss is counted when time passes this
};

struct PlotResult {
  enum class Kind {
    kConfirmedTrack, ///< updated a confirmed track
    kTentativeTrack, ///< updated a tentative track (see confirmed_now)
    kNewTrack,       ///< started a tentative track
    kDuplicate,      ///< dropped: a second plot for a track already hit this scan
  };
  Kind kind = Kind::kNewTrack;
  std::uint64_t track_id = 0;
  TrackNumber number = 0;      ///< the track's number when confirmed (now or before), else 0
  bool confirmed_now = false;  ///< this plot confirmed the track
  double nis = 0.0;            ///< NIS of the plot against the track it updated (0 for new tracks)
};

class PlotTracker {
 public:
  /// Throws std::invalid_argument on an invalid M-of-N, deleter or period.
  explicit PlotTracker(const PlotTrackerConfig& cfg = {});

  /// Associates one plot (bias already removed, see geo/correction.hpp) measured at t.
  PlotResult process(Time t, const Polar& z, const MeasurementNoise& noise);
  /// Records misses up to t and deletes tracks (process() does this first).
  void advance(Time t);

  const std::vector<ManagedTrack>& tracks() const { return tracks_; }
  int confirmed_count() const;
  int tentative_count() const;
  /// The confirmed track with this number, or nullptr.
  const ManagedTrack* find(TrackNumber number) const;
  /// Numbers of the confirmed tracks deleted since the last call (in deletion order).
  std::vector<TrackNumber> take_deleted();

 private:
  TrackNumber allocate_number();

  PlotTrackerConfig cfg_;
  MofNInitiator initiator_;
  MissDeleter deleter_;
  std::vector<ManagedTrack> tracks_;
  std::vector<TrackNumber> deleted_;
  std::uint64_t next_id_ = 1;
  TrackNumber next_number_ = 1;
};

}  // namespace radreg
