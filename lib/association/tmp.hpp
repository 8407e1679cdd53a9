// The voting step and the track match percentage (method.md §1.2 steps 2-3).
//
// Voting, per radar point: the gated ADS-B points (association/gate.hpp) and the radar point are
// clustered by K-Medoids with K = the number of distinct flights among the gated points; if every
// ADS-B point in the radar point's cluster belongs to one flight, the point votes for that flight.
// Outcomes:
//   kVote        - the cluster's ADS-B points are all of one flight (K = 1 is a vote for it: one
//                  cluster holds every point, trivially pure);
//   kAmbiguous   - the cluster mixes flights (e.g. two flights crossing): no vote;
//   kNoCandidate - no ADS-B point in the gate, or the radar point's cluster holds no ADS-B point.
// Distance: Euclidean in radar ENU with the up axis scaled by `vertical_weight` (default 0.5: a
// radar's height error is typically twice its horizontal error, and the gate already did the
// coarse height test). The points are put in a canonical order (flight, time) before clustering
// so the vote does not depend on the order ADS-B arrived in.
//
// Track match percentage, per radar track over a sliding time window (`window_s`):
//   TMP(i, j) = votes of track i for flight j / denominator,
// denominator (configurable):
//   kVotes               - votes cast (the paper: "share of the flight numbers stored");
//   kVotesAndNoCandidate - votes + plots with no candidate (default): a point that saw no ADS-B
//                          counts against, so a non-cooperative target that crosses a flight for
//                          a few scans stays far below the threshold; ambiguous points (mixed
//                          clusters at crossings) are neutral, so a crossing does not end a true
//                          association;
//   kAllPlots            - every plot of the track in the window.
// Track i is associated with its best flight j when TMP(i, j) >= threshold (default 0.85,
// compared with a 1e-9 tolerance so that 17/20 is exactly 85 %) and j has >= min_votes votes.
// The window is a ring buffer of at most max_plots entries (bounded memory, O(1) per plot).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "association/kmedoids.hpp"
#include "sync/adsb_history.hpp"
#include "types/samples.hpp"

namespace radreg {

enum class VoteKind : std::uint8_t { kVote, kAmbiguous, kNoCandidate };

struct Vote {
  VoteKind kind = VoteKind::kNoCandidate;
  Icao24 icao24 = 0;        ///< the flight voted for (kVote only)
  int flights_in_gate = 0;  ///< K
};

struct ClusterConfig {
  double vertical_weight = 0.5;  ///< scale of the ENU up axis in the clustering distance
  KMedoidsOptions kmedoids;      ///< init (BUILD by default) and seed
};

/// The voting step for one radar point at ENU `radar_enu_m` with its gated ADS-B points.
/// `gated` is reordered (sorted by flight, then time).
Vote vote(const Eigen::Vector3d& radar_enu_m, std::vector<AdsbPoint>& gated,
          const ClusterConfig& config);

enum class TmpDenominator { kVotes, kVotesAndNoCandidate, kAllPlots };

struct TmpConfig {
  double threshold = 0.85;     ///< TMP needed to associate (paper: 85 %)
  double window_s = 80.0;      ///< sliding window: plots with time > (newest - window_s); 20 scans at 4 s
  std::size_t max_plots = 64;  ///< ring capacity per track (oldest dropped beyond it)
  int min_votes = 5;           ///< votes needed for the best flight before associating
  TmpDenominator denominator = TmpDenominator::kVotesAndNoCandidate;
};

/// Sliding-window vote counts of one radar track.
class TrackMatchWindow {
 public:
  explicit TrackMatchWindow(const TmpConfig& config = {});

  /// Adds the vote of the track's plot at time t and drops the entries that left the window
  /// (time <= newest - window_s) or exceed the ring capacity. Times are expected in order; a plot
  /// older than the newest is still counted (and leaves the window by the newest's clock).
  void add(Time t, const Vote& v);

  struct Best {
    Icao24 icao24 = 0;
    int votes = 0;
    double tmp = 0.0;
  };
  /// Flight with the most votes in the window (ties: `prefer` if tied, else the lowest address);
  /// std::nullopt when there is no vote.
  std::optional<Best> best(std::optional<Icao24> prefer = std::nullopt) const;

  int votes(Icao24 icao24) const;
  double tmp(Icao24 icao24) const;  ///< votes / denominator (0 when the denominator is 0)
  /// TMP(j) >= threshold (with tolerance): what keeps an existing association.
  bool reaches_threshold(Icao24 icao24) const;
  /// reaches_threshold(j) and votes(j) >= min_votes: what starts an association.
  bool meets(Icao24 icao24) const;

  int plots() const { return static_cast<int>(size_); }
  int denominator() const;
  int ambiguous() const { return ambiguous_; }
  int no_candidate() const { return no_candidate_; }
  int total_votes() const { return total_votes_; }
  Time newest() const { return newest_; }

 private:
  struct Entry {
    Time t = 0.0;
    VoteKind kind = VoteKind::kNoCandidate;
    Icao24 icao24 = 0;
  };
  void pop_oldest();

  TmpConfig config_;
  std::vector<Entry> ring_;
  std::size_t head_ = 0, size_ = 0;
  std::vector<std::pair<Icao24, int>> counts_;  // flights with votes in the window
  int ambiguous_ = 0, no_candidate_ = 0, total_votes_ = 0;
  Time newest_ = -std::numeric_limits<double>::infinity();
};

}  // namespace radreg
