// Track initiation for plots that carry no radar track number: M-of-N confirmation logic
// ("initiator" in Stone Soup's vocabulary). The plot-to-track bookkeeping that uses it is
// the Tracker (tracking/tracker.hpp); deletion is tracking/deleter.hpp.
//
// A track has one detection *opportunity* per radar scan. Its HitHistory records, for each
// opportunity, whether a plot was associated (hit) or not (miss). A tentative track is
//   * confirmed as soon as it has ≥ M hits in its last N opportunities;
//   * abandoned ("fails") as soon as it has more than N − M misses since it was started: it can no
//     longer reach M hits within its first N opportunities.
// So a tentative track is resolved within N opportunities (e.g. 2-of-3: hit, miss, hit confirms;
// hit, miss, miss fails). The plot that starts a track is its first hit.
#pragma once

#include <cstdint>

namespace radreg {

/// Hit/miss record of one track over its detection opportunities (at most the last 32 kept).
struct HitHistory {
  std::uint32_t bits = 0;     ///< bit i set: hit at the i-th most recent opportunity (bit 0 = last)
  int opportunities = 0;      ///< opportunities so far
  int hits = 0;               ///< hits so far
  int consecutive_misses = 0; ///< misses since the last hit

  void record(bool hit);
  /// Hits among the last n opportunities (n ≤ 32).
  int hits_in_last(int n) const;
  int misses() const { return opportunities - hits; }
};

struct MofNConfig {
  int m = 2; ///< hits required ...
  int n = 3; ///< ... within this many opportunities (1 ≤ m ≤ n ≤ 32)
};

class MofNInitiator {
 public:
  /// Throws std::invalid_argument unless 1 ≤ m ≤ n ≤ 32.
  explicit MofNInitiator(MofNConfig cfg = {});
  /// A tentative track with this history is confirmed.
  bool confirms(const HitHistory& h) const;
  /// A tentative track with this history can no longer be confirmed: delete it.
  bool fails(const HitHistory& h) const;
  const MofNConfig& config() const { return cfg_; }

 private:
  MofNConfig cfg_;
};

}  // namespace radreg
