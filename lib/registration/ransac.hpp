// RANSAC coarse rigid alignment of a radar track cloud onto its ADS-B cloud (paper §2.1 step 2).
//
// Hypotheses are minimal 3-point rigid fits (Kabsch) on random point pairs; a pair is the radar
// plot and the ADS-B position synced to the same plot time (the correspondence is known from the
// MatchedPair, so no feature matching is needed). The consensus of a hypothesis is scored MSAC-style
// (Σ min(d², τ²), τ = inlier distance) on a strided subsample; the best hypothesis is refit on all
// its inliers and initialises ICP. Near-collinear samples (straight tracks) are rejected; when no
// sample passes, 1-point translation-only hypotheses are used instead, and the inlier refit then
// keeps the rotation that the cloud cannot constrain near zero (rotation prior).
#pragma once

#include <cstddef>
#include <span>

#include "types/random.hpp"
#include "registration/rigid_fit.hpp"

namespace radreg {

struct RansacConfig {
  int iterations = 64;               ///< at most this many hypotheses
  int min_iterations = 5;            ///< at least this many (when the cloud allows)
  double inlier_distance_m = 500.0;  ///< τ: |to_i − T(from_i)| < τ is an inlier
  double min_inlier_share = 0.5;     ///< success needs at least this share of inliers
  double confidence = 0.999;         ///< adaptive stop once P(an all-inlier sample drawn) ≥ this
  std::size_t max_points = 64;       ///< consensus scored on ≤ this many points (0: all)
  /// A minimal sample is degenerate when its triangle's smallest altitude is below this (m);
  /// ≤ 0: 2 × inlier_distance_m.
  double min_sample_spread_m = 0.0;
  /// λ (m²) of the rotation prior in the final inlier refit (see refine_rigid).
  double rotation_prior_weight_m2 = 0.0;
};

struct RansacResult {
  bool success = false;           ///< inlier share ≥ min_inlier_share
  RigidTransform transform;       ///< to ≈ R·from + t (identity if the clouds are empty)
  std::size_t inliers = 0;        ///< among all points, with the final transform
  double inlier_share = 0.0;
  int hypotheses = 0;             ///< hypotheses scored
  bool translation_only = false;  ///< no non-degenerate 3-point sample: 1-point hypotheses used
};

/// Aligns `from` onto `to` (index-aligned correspondences, equal sizes). Deterministic given rng.
RansacResult ransac_align(std::span<const Vec3> from, std::span<const Vec3> to,
                          const RansacConfig& config, Rng& rng);

}  // namespace radreg
