// Associator: radar tracks <-> ADS-B flights for ONE radar (method.md §1.2), incremental, with
// bounded memory, the same code in real time and offline. A Stone-Soup-style component: built
// from a RadarFrame and a config, fed samples, asked for its state.
//
// Driving it:
//   Associator a(frame, config);
//   a.add_adsb(report);                       // every ADS-B report, as it comes
//   auto events = a.add_scan(plots);          // every radar scan (or any batch of plots)
//   a.flight_of(track);  a.states();          // association state, e.g. to publish
//   auto pairs = a.take_matched_pairs();      // associated plots + synced ADS-B, for registration
//   auto last = a.flush();                    // end of a recording: process what is pending
// Offline, feed the recording in time order (associate_recording() below does exactly that).
//
// What happens to a plot (all in association/gate.hpp, tmp.hpp):
//  1. It waits until the ADS-B that can fall in its gate has arrived: a plot at T is processed
//     once an ADS-B report later than T + scan_period + adsb_lateness_s has been added (or, if
//     ADS-B stalls, once a radar plot later than T + scan_period + max_wait_s has). Pending plots
//     are processed in (time, track number) order, so results do not depend on batch boundaries.
//  2. Coarse gate: the recent ADS-B points within the scan period, the height limit and the
//     horizontal radius (a grid index: the clustering is local to the gate neighbourhood).
//  3. Vote: K-Medoids over the radar point and the gated points, K = flights in the gate
//     (skipped when K = 1: the one cluster is pure by construction).
//  4. TMP window of the plot's radar track updated (O(1)); the association decided:
//     - associated with flight j: it ends when TMP(i, j) < threshold (reason kOtherFlightWins if
//       another flight now has more votes, else kTmpBelowThreshold); a new flight that meets the
//       threshold is then associated at once. Exception: while EVERY plot in the window is
//       ambiguous (TMP = 0 / 0: two flights in formation, a long crossing) there is no evidence
//       either way and the association holds;
//     - not associated: the best flight j is associated when TMP >= threshold and votes >=
//       min_votes, unless j is already associated with another track k: one flight, one radar
//       track — i takes j only with a strictly higher TMP than k's (k then ends with
//       kFlightTakenByOtherTrack), otherwise i stays unassociated;
//     - a track with no plot for track_timeout_s is dropped (kTrackTimeout).
//  5. If the track is associated and the plot voted for its flight, a MatchedPair is made from
//     the plot and the flight's ADS-B synced to the plot's time (local not-a-knot spline).
// Every start and end is returned as an AssociationEvent, timed by the plot that caused it (or,
// for a timeout, the time the track was last seen + timeout).
//
// Track numbers: every plot is assumed to carry a track number (the radar's own, or one given by
// a tracker's initiation upstream): TMP is per radar track. Plots without one are counted and
// ignored. One Associator serves one radar: track numbers are taken as unique within it.
//
// Cost per plot: one grid query (2 x 2 cells), one K-Medoids on ~10-30 points when two or more
// flights share the gate, O(1) window update, one local spline for the pair. Nothing passes
// over the TMP windows; the one per-scan loop is the timeout sweep over the live tracks.
// Measured (tests/bench/association_bench.cpp): ~0.6-0.9 ms CPU per scan at 500 targets.
// Memory: ADS-B history (retention_s), gate points (a few scan periods), one ring buffer of at
// most tmp.max_plots entries per live track, the pending plots, and the undrained pairs.
#pragma once

#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "association/gate.hpp"
#include "association/tmp.hpp"
#include "geo/frames.hpp"
#include "sync/adsb_history.hpp"
#include "types/pairs.hpp"
#include "types/enum_names.hpp"
#include "types/samples.hpp"

namespace radreg {

struct AssociatorConfig {
  GateConfig gate;        ///< scan period, height limits, horizontal radius
  ClusterConfig cluster;  ///< clustering metric and K-Medoids options
  TmpConfig tmp;          ///< threshold (0.85), window, min votes, denominator
  /// ADS-B kept for the sync (a minute is plenty: a plot waits at most a few scans) and the
  /// spline rules. Raised automatically if shorter than the longest a plot can wait.
  AdsbHistoryConfig adsb = [] {
    AdsbHistoryConfig c;
    c.retention_s = 60.0;
    return c;
  }();
  double adsb_lateness_s = 1.0;  ///< wait for ADS-B up to T + scan_period + this before gating
  double max_wait_s = 10.0;      ///< ... but no longer than radar time T + scan_period + this
  double track_timeout_s = 60.0; ///< a track not seen for this long is dropped
  bool emit_matched_pairs = true;
  /// Pairs only for plots that voted for the associated flight (true), or for every plot of an
  /// associated track (false; includes ambiguous plots at crossings).
  bool pairs_require_vote = true;
};

enum class AssociationEventKind { kStarted, kEnded };

enum class AssociationEndReason {
  kNone,                     ///< (kStarted events)
  kTmpBelowThreshold,        ///< TMP of the current pair fell below the threshold
  kOtherFlightWins,          ///< ... and another flight now has more votes (target swap)
  kFlightTakenByOtherTrack,  ///< another radar track reached a higher TMP for the flight
  kTrackTimeout,             ///< the radar track was not seen for track_timeout_s
  kIdentityUncertain,        ///< the tracker could not tell this track from another (identity_reset)
};
inline constexpr int kAssociationEndReasons = 6;
inline constexpr EnumName<AssociationEndReason> kAssociationEndReasonNames[] = {
    {AssociationEndReason::kNone, "none"},
    {AssociationEndReason::kTmpBelowThreshold, "tmp_below_threshold"},
    {AssociationEndReason::kOtherFlightWins, "other_flight_wins"},
    {AssociationEndReason::kFlightTakenByOtherTrack, "flight_taken"},
    {AssociationEndReason::kTrackTimeout, "track_timeout"},
    {AssociationEndReason::kIdentityUncertain, "identity_uncertain"},
};

struct AssociationEvent {
  AssociationEventKind kind = AssociationEventKind::kStarted;
  AssociationEndReason reason = AssociationEndReason::kNone;
  TrackNumber track = 0;
  Icao24 icao24 = 0;
  Time time = 0.0;        ///< time of the plot that caused the event (s)
  double tmp = 0.0;       ///< TMP(track, icao24) at the event
  int votes = 0;          ///< votes for icao24 in the window at the event
  int denominator = 0;    ///< TMP denominator at the event
};

/// Association state of one radar track, for publishing.
struct TrackAssociationState {
  TrackNumber track = 0;
  bool associated = false;
  Icao24 icao24 = 0;              ///< associated flight (when associated)
  Time associated_since = 0.0;    ///< time of the kStarted event (when associated)
  double tmp = 0.0;               ///< TMP of the associated flight (0 when not associated)
  bool has_best = false;          ///< some flight has votes in the window
  Icao24 best_icao24 = 0;         ///< flight with the most votes
  double best_tmp = 0.0;
  int best_votes = 0;
  int window_plots = 0;           ///< plots in the window
  int denominator = 0;            ///< TMP denominator
  int ambiguous = 0;              ///< plots with a mixed cluster in the window
  int no_candidate = 0;           ///< plots with no ADS-B candidate in the window
  Time last_plot_time = 0.0;
};

struct AssociatorStats {
  std::size_t plots_received = 0;
  std::size_t plots_processed = 0;
  std::size_t plots_without_track = 0;  ///< ignored (no track number)
  std::size_t votes = 0, ambiguous = 0, no_candidate = 0;
  std::size_t clusterings = 0;          ///< K-Medoids runs (K >= 2)
  std::size_t pairs_emitted = 0;
  std::size_t pairs_unsynced = 0;       ///< associated votes whose ADS-B could not be synced
  // plots with a Mode S address (the vote goes only to that address's flight, when in the gate)
  std::size_t address_agreements = 0;   ///< the clustering voted for the plot's address
  std::size_t address_decided = 0;      ///< the clustering could not choose; the address did
  std::size_t address_disagreements = 0;///< the clustering voted for another flight (overruled)
  std::size_t address_out_of_gate = 0;  ///< the address's ADS-B is elsewhere: no vote by address
  std::size_t pending_plots = 0, gate_points = 0, adsb_flights = 0, tracks = 0;
};

class Associator {
 public:
  explicit Associator(const RadarFrame& frame, AssociatorConfig config = {});

  /// Adds one ADS-B report (any order across flights; late reports are accepted).
  void add_adsb(const AdsbReport& report);
  /// Adds a batch of radar plots (typically one scan; may be empty) and processes every pending
  /// plot whose ADS-B neighbourhood is complete. Returns the association events that occurred.
  std::vector<AssociationEvent> add_scan(std::span<const RadarPlot> plots);
  /// Processes every pending plot now, whatever ADS-B has arrived (end of a recording).
  std::vector<AssociationEvent> flush();
  /// The tracker could not tell radar track `track` from another one at time t (two tracks in one
  /// gate: a crossing, a possible swap): from its first plot at or after t, the track's votes start
  /// afresh and its association, if any, ends (kIdentityUncertain) — a swapped track never carries
  /// the other aircraft's association.
  void identity_reset(TrackNumber track, Time t);

  /// Flight associated with a radar track, if any.
  std::optional<Icao24> flight_of(TrackNumber track) const;
  /// Radar track associated with a flight, if any.
  std::optional<TrackNumber> track_of(Icao24 icao24) const;
  /// State of one track (std::nullopt when unknown or dropped).
  std::optional<TrackAssociationState> state(TrackNumber track) const;
  /// State of every live track, sorted by track number.
  std::vector<TrackAssociationState> states() const;

  /// Matched pairs produced since the last call (moved out).
  std::vector<MatchedPair> take_matched_pairs();

  const AdsbHistory& adsb() const { return adsb_; }
  const RadarFrame& frame() const { return frame_; }
  const AssociatorConfig& config() const { return config_; }
  AssociatorStats stats() const;

 private:
  struct Track {
    explicit Track(const TmpConfig& c) : window(c) {}
    TrackMatchWindow window;
    std::optional<Icao24> flight;
    Time since = 0.0;
    Time last_seen = 0.0;
  };

  std::vector<AssociationEvent> process(bool all);
  void process_plot(const RadarPlot& p, std::vector<AssociationEvent>& events);
  void decide(TrackNumber id, Track& tr, Time t, std::vector<AssociationEvent>& events);
  Vote address_vote(const RadarPlot& p, Vote v);
  void end(TrackNumber id, Track& tr, Time t, AssociationEndReason why,
           std::vector<AssociationEvent>& events);
  void start(TrackNumber id, Track& tr, Icao24 f, Time t, std::vector<AssociationEvent>& events);
  void sweep_timeouts(Time now, std::vector<AssociationEvent>& events);
  void expire_gate();

  RadarFrame frame_;
  AssociatorConfig config_;
  AdsbHistory adsb_;
  CoarseGate gate_;
  std::vector<RadarPlot> pending_;  // sorted by (time, track)
  std::unordered_map<TrackNumber, Track> tracks_;
  std::unordered_map<Icao24, TrackNumber> owner_;  // flight -> associated track
  std::vector<MatchedPair> pairs_;
  std::unordered_map<TrackNumber, std::vector<Time>> resets_;  // identity resets not yet applied, sorted
  std::vector<AdsbPoint> gated_;  // scratch
  Time latest_radar_ = -std::numeric_limits<double>::infinity();
  Time processed_until_ = -std::numeric_limits<double>::infinity();
  Time last_sweep_ = -std::numeric_limits<double>::infinity();
  AssociatorStats stats_;
};

/// Result of associating a whole recording.
struct RecordingAssociation {
  std::vector<AssociationEvent> events;
  std::vector<MatchedPair> pairs;
  std::vector<TrackAssociationState> final_states;
  AssociatorStats stats;
};

/// Runs an Associator over a recording: plots and reports in any order are merged by time and
/// fed as they would arrive live (ADS-B up to each plot's time, plots in batches of
/// `batch_s` of radar time), then flushed. The same results as a live run fed in time order.
RecordingAssociation associate_recording(const RadarFrame& frame, const AssociatorConfig& config,
                                         std::span<const RadarPlot> plots,
                                         std::span<const AdsbReport> reports, double batch_s = 1.0);

}  // namespace radreg
