// Association scored against a simulated scenario's truth: precision and recall of the radar
// track <-> ADS-B flight association, per radar track and per plot.
//
// Scored on the scenario's first radar (SimOutput::radars[0]).
//
// Truth. The simulator gives every flight one radar track number per radar and tags every plot
// with its flight (SimPlot::flight). The true flight of a plot's track is that
// flight's icao24 when the flight is cooperative; a non-cooperative flight has NO true ADS-B
// flight (any association of its track is wrong).
//
// Decision. What radreg decided for plot i: the flight its radar track was associated with at the
// plot's time, or none. From an AssociationTimeline (the Associator's events) it is
// timeline.flight_at(track, plot time): intervals are [start, end), so the plot that started an
// association is associated and the plot that ended it is not. An interval that holds no plot
// (started and ended at the same time) has no effect on any figure below.
//
// A plot "has ADS-B" when its flight is cooperative and has an ADS-B report within the coarse
// gate's time window of the plot, |T_plot - T_adsb| < gate_window_s (the Associator's scan period):
// only then can it vote.
//
// Per plot:
//   associated plots = plots with a decision;
//   correct plots    = associated plots whose decision is the true flight;
//   precision        = correct / associated (1 when nothing was associated);
//   recall           = correct plots with ADS-B / plots with ADS-B (nothing excluded: the plots
//                      a track needs before its first association — min_votes - 1 of them at
//                      least — count as missed, so per-plot recall measures the latency too; a
//                      correct plot without ADS-B, e.g. in a short ADS-B gap, counts for
//                      precision only).
//
// Per radar track (a track = one simulated flight's track number):
//   an association = a (track, flight) pair that is the decision of at least one plot; distinct
//                    pairs are counted once however often the pair ended and restarted;
//   precision      = correct pairs (flight = the track's true flight) / all pairs;
//   eligible track = cooperative with >= min_plots plots that have ADS-B. EXCLUDED from the
//                    recall denominator: cooperative tracks with fewer such plots, because the
//                    Associator by design needs min_votes votes (TmpConfig::min_votes, default 5)
//                    before it associates anything; no correct configuration can associate them.
//                    They are counted (`short_tracks`) and still count in precision: a wrong
//                    association of a short track is a wrong association;
//   recalled track = eligible, and associated with its true flight for at least one plot;
//   recall         = recalled / eligible;
//   majority recall = eligible tracks associated with their true flight on >= majority_fraction
//                    (default 50 %) of their plots with ADS-B (correct plots with ADS-B /
//                    plots with ADS-B) / eligible (a stricter view: a track
//                    that is recalled only briefly does not count).
// Non-cooperative tracks associated = non-cooperative tracks with at least one associated plot.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "association/pairing.hpp"
#include "sim/simulator.hpp"

namespace radreg {

struct AssociationScoreConfig {
  double gate_window_s = 4.0;      ///< |T_plot - T_adsb| below this: the plot "has ADS-B" (s)
  int min_plots = 5;               ///< plots with ADS-B a cooperative track needs to be eligible
  double majority_fraction = 0.5;  ///< share of a track's plots with ADS-B for majority recall
};

/// Outcome of one radar track.
struct TrackAssociationScore {
  TrackNumber track = 0;
  std::size_t flight = 0;         ///< index into SimOutput::flights
  Icao24 icao24 = 0;              ///< that flight's address (its true ADS-B flight if cooperative)
  bool cooperative = true;
  std::size_t plots = 0;          ///< plots of the track
  std::size_t plots_with_adsb = 0;
  std::size_t associated_plots = 0;
  std::size_t correct_plots = 0;  ///< associated with the true flight
  std::size_t correct_plots_with_adsb = 0;
  std::size_t wrong_plots = 0;    ///< associated with another flight
  std::vector<Icao24> flights;    ///< distinct flights ever associated, sorted
  bool eligible = false;          ///< counts in the per-track recall denominator
  bool recalled = false;          ///< eligible and associated with the true flight at some plot
  bool majority = false;  ///< eligible, correct_plots_with_adsb >= majority_fraction x plots_with_adsb
  Time first_plot = 0.0, last_plot = 0.0;
  std::optional<Time> first_correct;  ///< time of the first plot associated with the true flight
};

struct AssociationScore {
  // per plot
  std::size_t plots = 0;             ///< every plot scored (all tracks)
  std::size_t plots_with_adsb = 0;   ///< recall denominator
  std::size_t associated_plots = 0;  ///< precision denominator
  std::size_t correct_plots = 0;            ///< precision numerator
  std::size_t correct_plots_with_adsb = 0;  ///< recall numerator
  std::size_t noncoop_associated_plots = 0;
  double plot_precision = 1.0;
  double plot_recall = 1.0;
  // per radar track
  std::size_t tracks = 0;                ///< radar tracks with at least one plot
  std::size_t cooperative_tracks = 0;
  std::size_t noncooperative_tracks = 0;
  std::size_t eligible_tracks = 0;       ///< recall denominator
  std::size_t short_tracks = 0;          ///< cooperative, excluded: < min_plots plots with ADS-B
  std::size_t tracks_associated = 0;     ///< tracks with at least one associated plot
  std::size_t associations = 0;          ///< distinct (track, flight) pairs: precision denominator
  std::size_t correct_associations = 0;
  std::size_t recalled_tracks = 0;
  std::size_t majority_tracks = 0;
  std::size_t noncoop_tracks_associated = 0;
  double track_precision = 1.0;
  double track_recall = 1.0;
  double track_majority_recall = 1.0;
  // from the timeline only (0 when scored from per-plot decisions)
  std::size_t intervals = 0;        ///< association intervals (kStarted events) of scored tracks
  std::size_t wrong_intervals = 0;  ///< ... whose flight is not the track's true flight
  std::vector<TrackAssociationScore> per_track;  ///< sorted by track number
};

/// Scores per-plot decisions: decisions[i] is the flight plot sim.radars[0].plots[i]'s track was
/// associated with at that plot's time (std::nullopt: not associated). decisions.size() must equal
/// sim.radars[0].plots.size() (throws std::invalid_argument otherwise). Plots without a track number are
/// skipped (the Associator ignores them).
AssociationScore score_association(const SimOutput& sim,
                                   std::span<const std::optional<Icao24>> decisions,
                                   const AssociationScoreConfig& config = {});

/// Scores an association timeline (decisions = timeline.flight_at(track, plot time)); also
/// counts the intervals of the scored tracks.
AssociationScore score_association(const SimOutput& sim, const AssociationTimeline& timeline,
                                   const AssociationScoreConfig& config = {});

/// The per-plot decisions of a timeline, aligned with sim.radars[0].plots.
std::vector<std::optional<Icao24>> plot_decisions(const SimOutput& sim,
                                                  const AssociationTimeline& timeline);

}  // namespace radreg
