// The single entry point of bias estimation (method.md §2.1 and §4): from matched pairs and the
// radar's nominal accuracy to the bias to apply, with both model fits, the model choice, the
// chosen estimate's covariance and Cramér–Rao bound, and residuals before and after.
//
//   pairs ─► model choice (train/held-back split): rigid pipeline (RANSAC → ICP per track → GA →
//            ML refit) and polar estimator on the training part, both scored on the held-back part
//        ─► the chosen model refit on all pairs (`refit_on_all`): the rigid ML refit starts
//            from the training estimate (the GA's choice among the training tracks' coarse biases
//            stays; with rigid.refine = false the GA reruns on all tracks' coarse biases), the
//            polar refit starts from the training estimate
//        ─► Bias + report.
//
// Honest inputs only: the pairs and the Prior (nominal accuracy, bias scales) — never the truth.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>

#include "registration/model_choice.hpp"
#include "registration/polar_estimator.hpp"
#include "registration/prior.hpp"
#include "registration/residuals.hpp"
#include "registration/rigid_estimator.hpp"
#include "types/bias.hpp"
#include "types/pairs.hpp"

namespace radreg {

struct RegistrationConfig {
  RigidEstimatorConfig rigid;
  PolarEstimatorConfig polar;
  ModelChoiceConfig choice;
  bool refit_on_all = true;       ///< refit the chosen model on all pairs
  std::size_t min_pairs = 30;     ///< fewer pairs: no estimate (report.valid = false)
  std::size_t max_stats_pairs = 4096;  ///< residual statistics on a strided subsample (0: all)
};

struct BiasReport {
  bool valid = false;             ///< an estimate was made (enough pairs)
  Bias bias;                      ///< the bias to apply (model = the choice; kNone if invalid)
  BiasModel chosen = BiasModel::kNone;
  ModelScores scores;             ///< held-back scores of none / rigid / polar
  HoldoutSplit split_used = HoldoutSplit::kEveryKthTrack;
  std::size_t train_pairs = 0, heldout_pairs = 0;
  RigidFit rigid;                 ///< all pairs if rigid was chosen and refit, else training part
  PolarFit polar;                 ///< all pairs if polar was chosen and refit, else training part
  bool rigid_refit = false, polar_refit = false;
  /// Of the chosen model's parameters: rigid 6×6 (δω rad, δt m; see RigidFit), polar 5×5
  /// (m, 1, deg, deg, s; see PolarFit); empty for kNone.
  Eigen::MatrixXd covariance, crlb;
  ResidualStats before;           ///< no correction (≤ max_stats_pairs pairs, strided)
  ResidualStats after;            ///< the same pairs, corrected with `bias`
  std::size_t tracks_used = 0;    ///< distinct (track, flight) pairs in the input
  std::size_t pairs_used = 0;
};

BiasReport estimate_bias(std::span<const MatchedPair> pairs, const RegistrationConfig& config,
                         const Prior& prior);

}  // namespace radreg
