// The tracker of one radar (Stone Soup's vocabulary): it holds the tracks, and for every plot an
// initiator decides whether the plot starts a track, an associator-gate picks the track a plot
// belongs to, a filter (tracking/filter.hpp) updates it, and a deleter removes tracks that are
// no longer fed. radregd's engine and radreg-eval drive it plot by plot, in time order.
//
// Two ways a plot finds its track, chosen per radar (NumberingPolicy):
//   * the radar's number (kRadar, and kAuto for plots that carry one): the plot belongs to the
//     track of its radar number; the first plot of a number starts the track at once (the
//     radar's tracker has initiated it). A radar tracker that drops a track and restarts it
//     under a new number is detected as continuity (RenumberConfig): a new number whose first
//     plot falls in the gate of a track whose own number went silent within the last few scans
//     (and whose Mode S address, if both have one, is the same) continues that track, which keeps
//     its output number — one stable output track per aircraft, so the association (keyed by the
//     output number) survives the renumbering. Silent numbered tracks are deleted after
//     track_timeout_s (TimeoutDeleter).
//   * radreg's own tracking (kOwn, and kAuto for plots without a number): nearest-neighbour
//     gating of the plot against each track's predicted position (χ² gate on the NIS of the CV
//     association filter's prediction and the plot's covariance; confirmed tracks first, then
//     tentative ones; a track takes at most one plot per half scan, another plot in its gate is
//     a duplicate), M-of-N confirmation of tentative tracks (MofNInitiator) with a speed limit,
//     deletion after consecutive missed scans (MissDeleter). Tentative tracks are not published.
//     Their number is bounded (max_tentative: a plot that would start one more is counted and
//     dropped — a clutter flood cannot grow memory or starve the confirmed tracks, which are
//     gated first). Confirmed own tracks get radreg's numbers, from first_own_number up, in a
//     range no radar number of the same radar can take (NumberOwner says whose number it is).
//
// Each track carries two filters: the association filter (a constant-velocity Kalman filter with
// generous process noise: gating, initiation and renumbering do not depend on the output filter,
// so the α-β and pass-through baselines associate exactly as radreg does) and the output filter
// (the configured model: what is published).
// Time rules: a plot not newer than its track's state is rejected (kOutOfOrder), the track is
// untouched. Memory: two filters per live track; deleted tracks are reported (drain_deleted).
#pragma once

#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tracking/deleter.hpp"
#include "tracking/filter.hpp"
#include "tracking/initiator.hpp"
#include "tracking/measurement.hpp"
#include "types/enum_names.hpp"
#include "types/samples.hpp"
#include "types/track.hpp"

namespace radreg {

/// Deletes a numbered track that has not been updated for `timeout_s` (data time).
class TimeoutDeleter {
 public:
  explicit TimeoutDeleter(double timeout_s) : timeout_(timeout_s) {}
  bool deletes(Time last_update, Time now) const { return now - last_update > timeout_; }
  double timeout_s() const { return timeout_; }

 private:
  double timeout_;
};

/// How a radar's plots find their tracks (see the header comment).
enum class NumberingPolicy { kRadar, kOwn, kAuto };
inline constexpr EnumName<NumberingPolicy> kNumberingPolicyNames[] = {
    {NumberingPolicy::kRadar, "radar"}, {NumberingPolicy::kOwn, "own"}, {NumberingPolicy::kAuto, "auto"}};

struct OwnTrackingConfig {
  MofNConfig confirm{3, 4};           ///< hits of the last opportunities to confirm
  int max_misses = 5;                 ///< a confirmed track is deleted after this many missed scans in a row
  double gate_nis = 16.27;            ///< χ²(3) at 99.9 %: the gate of a plot on a track
  /// The manoeuvre gate: a plot no track's gate takes is tried on the confirmed tracks with this
  /// much more process noise (m²/s³, horizontal; a tenth of it vertical) — a turn or a speed
  /// change the CV prediction does not expect (4σ ≈ 1 km over 5 s: real trajectories carry
  /// speed jumps of tens of m/s) — before it may start a tentative track. A track that takes a
  /// plot this way gets that noise in its association filter (it re-converges at once). Measured
  /// on primary-clutter: track-number changes per flight 0.27 without it, 0.05 with it, 0.13
  /// with it restricted to the scan after a hit.
  double manoeuvre_q = 2000.0;
  double max_speed_mps = 600.0;       ///< a tentative track faster than this fails (not an aircraft)
  double miss_slack = 0.5;            ///< a plot may be this share of a scan late before it is a miss
  double duplicate_fraction = 0.5;    ///< a track takes at most one plot per this share of a scan
  std::size_t max_tentative = 4096;   ///< tentative tracks per radar (a flood bound)
  TrackNumber first_own_number = 0x80000000u;  ///< radreg's numbers: [first_own_number, 2³²−1]
};

struct RenumberConfig {
  bool enabled = true;
  double max_silence_scans = 3.5;     ///< the old number went silent at most this many scans ago
  double min_silence_scans = 0.5;     ///< ... and at least this many (not hit in the current scan)
  double gate_nis = 16.27;            ///< the new number's first plot is in the old track's gate
  std::uint32_t min_plots = 3;        ///< the old track has a velocity (not a one-plot track)
  /// With the same Mode S address on both, the aircraft is known: any track length, and only a
  /// plausibility gate (NIS ≤ this: ~10 σ).
  double address_gate_nis = 100.0;
  /// A continuity is provisional until this many more plots of the new number fell in the
  /// track's gate; a plot outside it, or the old number coming back, undoes it (the old track
  /// gets its state back, the new number its own track).
  int verify_plots = 2;
};

struct TrackerConfig {
  FilterSettings filter;              ///< the output filter of every track
  /// The association filter: CV, generous process noise (manoeuvres), wide initial velocity.
  CvConfig association{40.0, 2.0, 150.0, 20.0};
  double scan_period_s = 4.0;
  NumberingPolicy numbering = NumberingPolicy::kRadar;
  double track_timeout_s = 60.0;      ///< TimeoutDeleter of numbered tracks
  /// Confirmed tracks per radar (a flood of fresh track numbers must not grow memory without
  /// bound): a plot that would start one more is dropped and counted (kCapped, track_capped).
  /// An ATC radar's tracker holds a few hundred to ~2000 tracks.
  std::size_t max_tracks = 4000;
  OwnTrackingConfig own;
  RenumberConfig renumber;
};

struct Track {
  TrackNumber number = 0;             ///< the output number
  NumberOwner owner = NumberOwner::kRadar;
  bool numbered = false;              ///< follows a radar number (else radreg's own tracking)
  TrackNumber radar_number = 0;       ///< the radar's current number (numbered tracks)
  bool confirmed = false;             ///< published (numbered tracks are confirmed at once)
  CvFilter gate;                      ///< the association filter
  TrackFilter filter;                 ///< the output filter
  HitHistory hits;                    ///< own tracks: hits and misses per scan
  Time first_update = 0.0;
  Time last_update = 0.0;             ///< data time of the last plot that updated it
  Time deadline = 0.0;                ///< own tracks: the next miss is counted when time passes this
  bool has_address = false;           ///< a Mode S address seen on its plots
  Icao24 address = 0;
  std::uint32_t plots = 0;
  /// Own tracks: the data time of the last plot that fell in this track's gate and another
  /// confirmed track's (a crossing: which track is which aircraft is in doubt from then on).
  Time identity_doubt = -std::numeric_limits<double>::infinity();
};

enum class TrackOutcome {
  kUpdated,      ///< the plot updated its (confirmed) track
  kStarted,      ///< the plot started (or restarted after a timeout) its confirmed track
  kRenumbered,   ///< the plot, with a new radar number, continued the track of an old one
  kConfirmed,    ///< the plot confirmed a tentative own track (published from now on)
  kTentative,    ///< the plot started or updated a tentative own track (not published)
  kDuplicate,    ///< dropped: a second plot for a track already hit this scan
  kCapped,       ///< dropped: it would start a tentative track beyond max_tentative, or a track beyond max_tracks
  kOutOfOrder,   ///< rejected: not newer than the track's state
};

struct TrackUpdate {
  TrackOutcome outcome = TrackOutcome::kOutOfOrder;
  const Track* track = nullptr;       ///< the track updated (valid until the next call), or nullptr
  /// The track is confirmed and was updated by this plot: publish its state.
  bool publish() const {
    return track && track->confirmed &&
           (outcome == TrackOutcome::kUpdated || outcome == TrackOutcome::kStarted ||
            outcome == TrackOutcome::kRenumbered || outcome == TrackOutcome::kConfirmed);
  }
};

struct TrackerStats {
  std::uint64_t renumbered = 0;       ///< radar renumberings followed as continuity (and kept)
  std::uint64_t renumber_undone = 0;  ///< provisional continuities undone by the verification
  std::uint64_t tentative_started = 0;
  std::uint64_t confirmed = 0;        ///< own tracks confirmed
  std::uint64_t own_deleted = 0;      ///< confirmed own tracks deleted after misses
  std::uint64_t tentative_failed = 0; ///< tentative tracks that failed M-of-N (or the speed limit)
  std::uint64_t duplicates = 0;
  std::uint64_t capped = 0;           ///< plots dropped by the tentative bound
  std::uint64_t numbered_deleted = 0; ///< numbered tracks deleted by the timeout
  std::uint64_t address_conflicts = 0;///< a plot's Mode S address differs from its track's
  std::uint64_t manoeuvre_gated = 0;  ///< plots taken by a confirmed track's manoeuvre gate
  std::uint64_t identity_doubts = 0;  ///< plots in the gates of two or more confirmed own tracks
  std::uint64_t track_capped = 0;     ///< plots dropped (or own tracks left tentative) by max_tracks
  std::uint64_t time_resets = 0;      ///< numbered tracks restarted: their time was > 2 scans ahead of their plot
};

class Tracker {
 public:
  explicit Tracker(const TrackerConfig& cfg);

  /// One plot (its number and address from `plot`), its bias-corrected measurement `m`.
  TrackUpdate on_plot(const RadarPlot& plot, const Measurement& m);

  std::size_t size() const { return live_; }
  std::size_t confirmed_count() const { return live_ - tentative_; }
  std::size_t tentative_count() const { return tentative_; }
  const TrackerStats& stats() const { return stats_; }
  const TrackerConfig& config() const { return cfg_; }
  /// The live confirmed track with this output number, or nullptr.
  const Track* find(TrackNumber number) const;

  /// Calls fn(output number) for each published track deleted since the last call, then forgets
  /// them (keeps the list's capacity: no allocation in steady state).
  template <class F>
  void drain_deleted(F&& fn) {
    for (TrackNumber n : deleted_) fn(n);
    deleted_.clear();
  }
  /// Calls fn(number, time) for each confirmed track whose identity came in doubt since the last
  /// call (Track::identity_doubt): its association, built on plots that may have been another
  /// aircraft's, must start afresh (Associator::identity_reset).
  template <class F>
  void drain_identity_doubts(F&& fn) {
    for (const auto& [n, t] : doubts_) fn(n, t);
    doubts_.clear();
  }

 private:
  using Slot = std::uint32_t;
  static constexpr Slot kNone = ~Slot{0};

  TrackUpdate on_numbered(const RadarPlot& plot, const Measurement& m);
  TrackUpdate on_own(const RadarPlot& plot, const Measurement& m);
  /// Records misses of own tracks and deletes tracks up to time t (amortised).
  void advance(Time t);
  Slot allocate();
  void release(Slot s);
  void start(Track& tr, const Measurement& m, const RadarPlot& plot);
  bool update(Track& tr, const Measurement& m, const RadarPlot& plot);
  /// NIS of z against the association filter's prediction of `tr` to m.time, or < 0 if not gated.
  double gate_nis(const Track& tr, const Measurement& m, const ConvertedMeasurement& c, double gate) const;
  /// The silent numbered track a new radar number continues, or kNone.
  Slot continuity(const RadarPlot& plot, const Measurement& m);
  TrackNumber allocate_own_number();
  /// A provisional continuity: the old track before the new number took it over.
  struct PendingLink {
    Slot slot = 0;
    TrackNumber old_number = 0;       // the radar number that went silent
    TrackNumber new_number = 0;
    Track before;                     // the track as it was
    RadarPlot first_plot;             // the new number's first plot and its measurement
    Measurement first;
    int verified = 0;
  };
  /// Undoes pending link `k`: the old track back, the new number's plots on a track of their own.
  void undo(std::size_t k);
  std::vector<PendingLink> pending_;

  TrackerConfig cfg_;
  TimeoutDeleter timeout_;
  MofNInitiator initiator_;
  MissDeleter miss_deleter_;
  std::vector<Track> slots_;
  std::vector<bool> used_;
  std::vector<Slot> free_;
  std::vector<Slot> active_;                          // live slots (for gating and the sweep)
  std::unordered_map<TrackNumber, Slot> by_radar_;    // radar number -> numbered track
  std::unordered_map<TrackNumber, Slot> by_output_;   // output number -> confirmed track
  // radar numbers whose track was deleted (timeout) and when: such a number coming back is the
  // same aircraft, not a renumbering (forgotten after two timeouts: bounded memory)
  std::unordered_map<TrackNumber, Time> retired_;
  Time last_retired_sweep_ = -1e300;
  std::vector<TrackNumber> deleted_;
  std::vector<std::pair<TrackNumber, Time>> doubts_;
  std::vector<Slot> gated_confirmed_;  // scratch of on_own
  std::size_t live_ = 0, tentative_ = 0;
  TrackNumber next_own_ = 0;
  Time last_advance_ = -1e300;
  TrackerStats stats_;
};

}  // namespace radreg
