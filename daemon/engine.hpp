// One radar's processing, free of DDS and threads so that it can be tested directly:
//   hot path  : on_plot (filter with the current bias, produce a FilteredTrack), on_adsb;
//   worker    : recompute_bias (association + estimation on a copy of the sliding window);
//   the bias  : an immutable snapshot swapped atomically (std::atomic<std::shared_ptr>), so the
//               hot path never waits for the worker and takes no lock to read it.
// Thread contract: on_plot is called by one thread at a time (the daemon serialises plots per
// radar); on_adsb and recompute_bias may run concurrently with it (the inbox has its own mutex).
//
// Data flow: the hot path appends each plot and ADS-B report to an inbox (a vector swap, no
// processing). The worker drains the inbox into the paper's associator (coarse gate, K-Medoids
// votes, TMP >= 85 %), which emits matched pairs (associated plots with the ADS-B spline-synced
// to the plot time); the pairs form the sliding window the bias is estimated from
// (registration/estimate_bias: rigid RANSAC+ICP+GA vs polar ML, chosen on held-back data).
#pragma once

#include <array>
#include <atomic>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <unordered_map>

#include "config.hpp"
#include "validate.hpp"
#include "association/associator.hpp"
#include "errormodel/track_noise.hpp"
#include "geo/frames.hpp"
#include "registration/adsb_integrity.hpp"
#include "registration/registration.hpp"
#include "tracking/tracker.hpp"
#include "types/bias.hpp"
#include "types/pairs.hpp"
#include "types/track.hpp"

namespace radreg {

/// What the hot path needs from the worker's last accepted estimate.
struct BiasSnapshot {
  BiasEstimate estimate;                         ///< version 0 = no bias yet
  MeasurementNoise noise;                        ///< noise level estimated from the data
  std::unordered_map<TrackNumber, Icao24> associations;  ///< radar track -> ADS-B flight
  std::unordered_map<TrackNumber, double> tmp;   ///< track match percentage of those associations
  std::unordered_map<TrackNumber, Time> associated_since;  ///< data time each association started
};

/// With this many times bias.min_pairs ADS-B pairs, their noise estimate is used alone (the
/// tracks' one takes some aircraft motion for noise: RadarEngine::choose_noise).
inline constexpr std::size_t kPairsPreferred = 2;

/// The measurement noise the worker chose for the filter, and what it was chosen from (every
/// worker run, see RadarEngine::choose_noise).
struct NoiseChoice {
  MeasurementNoise noise;       ///< what the filter uses from now on
  TrackNoiseEstimate track;     ///< from the radar's own confirmed tracks (third differences)
  MeasurementNoise pairs;       ///< from the ADS-B pairs (corrected radar − synced ADS-B), if pair_samples > 0
  std::size_t pair_samples = 0; ///< 0: no pair estimate (no bias yet, or too few pairs)
  /// Per axis (range, azimuth, elevation): 'n' the previous noise kept (the nominal prior until
  /// an estimate has enough samples), 't' tracks only, 'p' pairs only, 'c' both combined.
  std::array<char, 3> source{'n', 'n', 'n'};
};

struct WorkerResult {
  bool attempted = false;   ///< enough data to try
  bool accepted = false;    ///< the new estimate passed the guard and was installed
  std::string reason;       ///< why not attempted / not accepted
  BiasEstimate estimate;    ///< the candidate (installed if accepted)
  std::size_t pairs = 0;
  BiasReport report;        ///< both fits and the model choice
  double candidate_residual_m = 0.0;
  double current_residual_m = 0.0;
  NoiseChoice noise;        ///< the noise chosen by this run (installed with the snapshot)
  /// Flights the ADS-B integrity checks left out of this run's window, by address.
  std::vector<FlightExclusion> excluded;
  /// Every flight of the window before the checks: (address, pairs), by address.
  std::vector<std::pair<Icao24, std::uint32_t>> window_flights;
  std::size_t pairs_excluded = 0;  ///< the window's pairs the checks left out
};

/// What became of a plot on the hot path.
enum class PlotOutcome {
  kPublished,  ///< it updated a confirmed track: `out` holds the track state to publish
  kHeld,       ///< accepted but nothing to publish (a tentative own track, a duplicate, the tentative bound)
  kRefused,    ///< not used (`reject` says why)
};

/// Elevation noise of a plot whose elevation was derived from Mode C: the height's uncertainty
/// (pressure vs geometric altitude, Mode C quantisation), metres.
inline constexpr double kModeCHeightSigmaM = 250.0;
/// Elevation noise of a plot with no elevation (2-D radar, no height): practically unknown.
inline constexpr double kUnknownElevationSigmaDeg = 3.0;

class RadarEngine {
 public:
  RadarEngine(const RadarConfig& radar, const FilterConfig& filter, const BiasConfig& bias);

  SensorId id() const { return radar_.id; }
  const RadarConfig& radar() const { return radar_; }
  const RadarFrame& frame() const { return frame_; }

  /// Hot path: tracks and filters one validated plot (see PlotOutcome).
  PlotOutcome on_plot(const RadarPlot& p, FilteredTrack& out, Reject& reject);
  /// Calls fn(output number) for each published track deleted since the last call (hot-path
  /// thread: after on_plot), so that its DDS instance can be disposed.
  template <class F>
  void drain_ended(F&& fn) {
    for (TrackNumber n : ended_) fn(n);
    ended_.clear();
  }
  /// The matched pairs of the sliding window (worker thread only: a copy).
  std::vector<MatchedPair> window_pairs() const { return {pairs_.begin(), pairs_.end()}; }
  /// The tracker's counts now (hot-path thread only, e.g. offline).
  const TrackerStats& tracker_stats_now() const { return tracker_.stats(); }
  /// The tracker's counts (renumberings, tentative tracks, the tentative bound ...): read it from
  /// the hot path's thread or while it is quiet (a snapshot for the status).
  TrackerStats tracker_stats() const {
    std::lock_guard lk(stats_mu_);
    return tracker_stats_;
  }
  /// Adds a validated ADS-B report to the sliding window.
  void on_adsb(const AdsbReport& a);

  /// Worker: feeds the plots and ADS-B received since the last call to the associator (the
  /// matched pairs join the sliding window). Cheap: its cost follows the input rate.
  void associate() { drain_inbox(); }
  /// Worker: associate(), then estimation + guard on a copy of the window; installs on success.
  WorkerResult recompute_bias();
  /// Plots and ADS-B reports dropped because the worker had not taken the previous ones yet
  /// (the inbox holds at most bias.max_window_plots plots and 20 times as many reports).
  std::uint64_t inbox_dropped() const { return inbox_dropped_.load(std::memory_order_relaxed); }
  /// Plots added to the window since the last recompute_bias.
  std::size_t new_plots() const { return new_plots_.load(std::memory_order_relaxed); }

  std::shared_ptr<const BiasSnapshot> bias() const { return bias_.load(std::memory_order_acquire); }
  /// Installs a bias (e.g. restored from the state file).
  void install(std::shared_ptr<const BiasSnapshot> b) { bias_.store(std::move(b), std::memory_order_release); }

  /// Confirmed (published) tracks.
  std::size_t track_count() const { return track_count_.load(std::memory_order_relaxed); }
  /// Association events so far: started, and ended by reason (AssociationEndReason order).
  std::uint64_t associations_started() const { return assoc_started_.load(std::memory_order_relaxed); }
  std::uint64_t associations_ended(AssociationEndReason r) const {
    return assoc_ended_[static_cast<std::size_t>(r)].load(std::memory_order_relaxed);
  }
  /// Plots whose Mode S address the clustering contradicted, and whose address's ADS-B was not
  /// in the gate (Associator::address_vote; updated by the worker).
  std::uint64_t address_disagreements() const { return address_disagreements_.load(std::memory_order_relaxed); }
  std::uint64_t address_out_of_gate() const { return address_out_of_gate_.load(std::memory_order_relaxed); }
  /// ADS-B integrity (bias worker): flights that began to be excluded from the window, by reason
  /// (IntegrityReason order; a flight counts once per exclusion episode), and the flights and
  /// pairs left out by the latest run.
  std::uint64_t integrity_excluded(IntegrityReason r) const {
    return integrity_excluded_[static_cast<std::size_t>(r)].load(std::memory_order_relaxed);
  }
  std::uint64_t integrity_excluded_flights_now() const { return integrity_flights_now_.load(std::memory_order_relaxed); }
  std::uint64_t integrity_excluded_pairs_now() const { return integrity_pairs_now_.load(std::memory_order_relaxed); }
  /// Newest plot time seen (data clock of this radar), 0 if none.
  Time latest_time() const { return latest_time_.load(std::memory_order_relaxed); }
  Time latest_adsb_time() const { return latest_adsb_.load(std::memory_order_relaxed); }

 private:
  /// The configured estimator on the window's pairs with `prior`; false when it gives no estimate.
  bool estimate(const std::vector<MatchedPair>& pairs, const Prior& prior, WorkerResult& r);

  void drain_inbox();
  void recompute(WorkerResult& r);
  /// The window's pairs less those of flights the integrity checks exclude: the report checks
  /// (AdsbReportMonitor) and, with `reference` (a bias), the consistency test against the radar.
  /// Adds the exclusions to `out` (once per flight).
  std::vector<MatchedPair> screen(const std::vector<MatchedPair>& pairs, const Bias* reference,
                                  const MeasurementNoise& noise, std::vector<FlightExclusion>& out) const;
  /// Counts the exclusion episodes of this run against the previous one's.
  void count_exclusions(const std::vector<FlightExclusion>& excluded, std::size_t pairs_excluded);
  /// The noise for the filter: the track estimate and the ADS-B pair estimate (with `bias`, if
  /// any) combined per axis, or `previous` for an axis neither has enough samples for.
  NoiseChoice choose_noise(const Bias* bias, const std::vector<MatchedPair>& pairs, const MeasurementNoise& previous) const;

  RadarConfig radar_;
  FilterConfig filter_cfg_;
  BiasConfig bias_cfg_;
  RadarFrame frame_;

  MeasurementNoise noise_for(const RadarPlot& p, const MeasurementNoise& learnt) const;

  // hot-path state (single thread)
  Tracker tracker_;
  mutable std::mutex stats_mu_;
  TrackerStats tracker_stats_;
  std::uint32_t stats_tick_ = 0;
  std::atomic<std::size_t> track_count_{0};
  std::atomic<Time> latest_time_{0.0};
  std::atomic<Time> latest_adsb_{0.0};

  // inbox (hot path -> worker)
  mutable std::mutex inbox_mu_;
  std::vector<RadarPlot> inbox_plots_;
  std::vector<AdsbReport> inbox_adsb_;
  std::vector<TrackNumber> ended_;  // hot path: deleted published tracks not yet drained
  std::vector<std::pair<TrackNumber, Time>> inbox_doubts_;  // identity doubts for the associator
  std::atomic<std::size_t> new_plots_{0};
  std::atomic<std::uint64_t> inbox_dropped_{0};
  std::atomic<std::uint64_t> assoc_started_{0};
  std::atomic<std::uint64_t> address_disagreements_{0}, address_out_of_gate_{0};
  std::array<std::atomic<std::uint64_t>, kAssociationEndReasons> assoc_ended_{};
  void count(const std::vector<AssociationEvent>& events);

  // worker state: association and the sliding window of matched pairs
  std::vector<RadarPlot> drained_plots_;
  std::vector<AdsbReport> drained_adsb_;
  std::vector<std::pair<TrackNumber, Time>> drained_doubts_;
  Associator associator_;
  std::deque<MatchedPair> pairs_;
  TrackNoiseEstimator track_noise_;  ///< fed with the plots of confirmed tracks (drain_inbox)
  RegistrationConfig reg_cfg_;
  Prior prior_;  ///< the nominal accuracy and bias scales; its noise is replaced by the learnt one

  AdsbReportMonitor adsb_monitor_;  ///< fed with every ADS-B report (drain_inbox)
  std::unordered_map<Icao24, IntegrityReason> excluded_before_;  ///< the previous run's exclusions
  std::array<std::atomic<std::uint64_t>, kIntegrityReasons> integrity_excluded_{};
  std::atomic<std::uint64_t> integrity_flights_now_{0}, integrity_pairs_now_{0};

  std::atomic<std::shared_ptr<const BiasSnapshot>> bias_;
  std::uint32_t next_version_ = 1;
};

}  // namespace radreg
