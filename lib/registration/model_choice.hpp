// Choosing between the rigid and the polar bias model by how well each explains data it was not
// fitted on.
//
// Split: every k-th track (tracks in (track number, ICAO address) order) is held back
// (`kEveryKthTrack`, default; whole tracks, so nothing of a held-back flight leaks into the fit);
// with fewer than two usable tracks, or too few held-back pairs, the latest `time_tail_share` of the
// time span is held back instead (`kTimeTail`). Both models are fitted on the training part.
//
// Score of a bias on the held-back pairs (lower is better): the mean Huber loss (k = huber_k) of
// the corrected 3-D ENU residual (residuals.hpp) divided by the pair's nominal per-axis σ
// (Prior, range-dependent), so that near and far targets weigh alike and outliers count linearly.
// The same normalisation for every model makes the scores comparable; "no correction" is scored
// too. The model with the lowest score is chosen (kNone only if `allow_none` and it beats both).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "registration/pair_subset.hpp"
#include "registration/polar_estimator.hpp"
#include "registration/prior.hpp"
#include "registration/rigid_estimator.hpp"
#include "types/bias.hpp"
#include "types/pairs.hpp"

namespace radreg {

enum class HoldoutSplit { kEveryKthTrack = 0, kTimeTail = 1 };

struct ModelChoiceConfig {
  HoldoutSplit split = HoldoutSplit::kEveryKthTrack;
  std::size_t every_kth = 4;
  double time_tail_share = 0.25;
  double huber_k = 3.0;
  bool allow_none = true;
  std::size_t min_heldout_pairs = 20;
};

struct ModelScores {
  double none = 0.0;
  double rigid = 0.0;   ///< +inf when the rigid fit failed
  double polar = 0.0;   ///< +inf when the polar fit failed
  std::size_t pairs = 0;
};

struct ModelChoice {
  BiasModel chosen = BiasModel::kNone;
  ModelScores scores;
  RigidFit rigid;   ///< fitted on the training part
  PolarFit polar;   ///< fitted on the training part
  HoldoutSplit split_used = HoldoutSplit::kEveryKthTrack;
  /// kEveryKthTrack: the per-track coarse biases of all tracks, training and held back (each
  /// from its own track only), reusable for a refit on everything. Empty for kTimeTail.
  std::vector<TrackCandidate> all_candidates;
  std::size_t train_pairs = 0, heldout_pairs = 0;
  std::size_t train_tracks = 0, heldout_tracks = 0;
};

/// The score above of `bias` on `pairs`.
double holdout_score(const PairSubset& pairs, const Bias& bias, const Prior& prior,
                     double huber_k);

ModelChoice choose_model(std::span<const MatchedPair> pairs, const ModelChoiceConfig& config,
                         const RigidEstimatorConfig& rigid_config,
                         const PolarEstimatorConfig& polar_config, const Prior& prior);

}  // namespace radreg
