// ICP fine rigid alignment of a radar track cloud onto its ADS-B cloud (paper §2.1 step 3).
//
// Point-to-point ICP: each iteration finds, for every (subsampled) transformed source point, its
// nearest neighbour in the target cloud through a k-d tree (nanoflann), keeps the closest
// `trim_share` of these correspondences (trimmed ICP: robust to outliers and to the ends of a
// track that have no counterpart), and takes one Gauss–Newton step of the rigid transform that
// minimises their mean squared distance (refine_rigid, optionally with a weak rotation prior so
// that a straight-line track, whose rotation about its own line is unobservable, keeps that
// rotation near zero instead of fitting noise). It stops when an iteration moves no point by
// more than `tolerance_m`.
//
// `kTime` replaces the nearest-neighbour search by the known time correspondences (point i ↔ i),
// which the MatchedPairs provide; `kNearestNeighbour` is the paper's method and the default.
#pragma once

#include <cstddef>
#include <span>

#include "registration/rigid_fit.hpp"

namespace radreg {

enum class IcpCorrespondence { kNearestNeighbour = 0, kTime = 1 };

struct IcpConfig {
  IcpCorrespondence correspondence = IcpCorrespondence::kNearestNeighbour;
  int max_iterations = 20;
  std::size_t max_source_points = 32;   ///< strided subsample of the source cloud (0: all)
  double trim_share = 0.9;              ///< keep this share of the closest correspondences
  double max_distance_m = 0.0;          ///< > 0: also drop correspondences farther than this
  double rotation_prior_weight_m2 = 0.0;  ///< λ of refine_rigid (m²); 0: plain least squares
  double tolerance_m = 0.05;            ///< converged when no point moves more than this
};

struct IcpResult {
  RigidTransform transform;       ///< target ≈ R·source + t
  int iterations = 0;
  bool converged = false;
  std::size_t correspondences = 0;  ///< kept in the last iteration
  double rms_m = 0.0;               ///< RMS distance of the kept correspondences, final transform
};

/// Aligns `source` onto `target` starting from `init`. For kTime the clouds must be
/// index-aligned; for kNearestNeighbour their sizes are independent. Deterministic.
IcpResult icp_align(std::span<const Vec3> source, std::span<const Vec3> target,
                    const RigidTransform& init, const IcpConfig& config);

}  // namespace radreg
