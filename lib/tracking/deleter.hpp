// Track deletion for confirmed tracks ("deleter" in Stone Soup's vocabulary): a confirmed track
// is deleted after `max_consecutive_misses` opportunities in a row without a plot, or, when
// `max_position_sigma_m` > 0, as soon as its position uncertainty √(trace P_pos) exceeds that
// (a track coasting so long its gate would swallow everything). Tentative tracks are the
// initiator's (tracking/initiator.hpp).
#pragma once

#include "tracking/initiator.hpp"
#include "tracking/kalman.hpp"

namespace radreg {

struct DeleterConfig {
  int max_consecutive_misses = 3;    ///< ≥ 1
  double max_position_sigma_m = 0.0; ///< metres; ≤ 0 disables the covariance test
};

class MissDeleter {
 public:
  /// Throws std::invalid_argument if max_consecutive_misses < 1.
  explicit MissDeleter(DeleterConfig cfg = {});
  /// The confirmed track with this history and covariance is to be deleted.
  bool deletes(const HitHistory& h, const Cov6& P) const;
  const DeleterConfig& config() const { return cfg_; }

 private:
  DeleterConfig cfg_;
};

}  // namespace radreg
