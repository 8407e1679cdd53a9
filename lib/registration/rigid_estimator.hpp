// The rigid bias of paper §2.1: measured = R·true + t in the radar's ENU frame.
//
// Pipeline: pairs → per-track clouds (radar = source, synced ADS-B = target) → RANSAC coarse
// alignment → ICP fine alignment (k-d tree nearest neighbours) → one coarse bias per track (the
// inverse of the alignment) → genetic algorithm picking the bias from that set by its fitness over
// the pairs of all tracks (genetic.hpp) → [beyond the paper, `refine`] a Huber-weighted
// Gauss–Newton ML refit of that bias on all pairs with their known time correspondences and a
// per-axis noise σ estimated from the residuals, which also gives the estimate's covariance and
// its Cramér–Rao bound. With `refine = false` the GA's choice is the result (the paper's method),
// and the covariance/CRLB are still evaluated at it. The refit iterates on a strided subsample of
// ≤ 4096 pairs first, then on all pairs (σ by 1.4826·MAD on ≤ 1024 / ≤ 8192 strided residuals).
//
// Correspondences: RANSAC's hypotheses and the refit use the known time correspondences of the
// MatchedPairs (plot ↔ ADS-B synced to the plot time); ICP uses k-d-tree nearest neighbours as the
// paper does (IcpConfig::correspondence = kTime switches it to the time correspondences).
//
// Defaults derived from the Prior (never from the truth): RANSAC's inlier distance is
// `inlier_sigmas` × the nominal 3-D error at the track's median range; the per-track rotation
// prior is λ = s²/σ_rot² (s = nominal per-axis σ there, σ_rot = Prior::rotation_scale_deg).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "registration/genetic.hpp"
#include "registration/icp.hpp"
#include "registration/pair_subset.hpp"
#include "registration/prior.hpp"
#include "registration/ransac.hpp"
#include "registration/track_clouds.hpp"
#include "types/bias.hpp"
#include "types/pairs.hpp"

namespace radreg {

struct RigidEstimatorConfig {
  RansacConfig ransac = [] {
    RansacConfig r;
    r.inlier_distance_m = 0.0;  // ≤ 0: derived per track from the Prior (see above)
    return r;
  }();
  IcpConfig icp;
  GeneticConfig genetic;
  std::size_t min_track_points = 10;  ///< tracks with fewer pairs give no candidate
  double inlier_sigmas = 3.0;
  bool rotation_prior = true;         ///< derive λ from the Prior for RANSAC refit and ICP
  double fitness_cap_sigmas = 5.0;    ///< c of the GA fitness
  std::size_t fitness_max_pairs = 512;
  bool refine = true;
  int refine_iterations = 8;
  double huber_k = 1.345;
  std::size_t max_refine_pairs = 0;   ///< strided subsample for the refit (0: all)
  std::uint64_t seed = 1;             ///< RANSAC (per track, mixed with its index) and GA
};

/// One track pair's coarse bias (paper: its "coarse bias function").
struct TrackCandidate {
  TrackNumber track_number = 0;
  Icao24 icao24 = 0;
  std::size_t points = 0;
  RigidBias bias;                     ///< measured = R·true + t, from this track alone
  bool ransac_success = false;
  bool ransac_translation_only = false;  ///< straight (collinear) track
  double ransac_inlier_share = 0.0;
  int icp_iterations = 0;
  bool icp_converged = false;
  double icp_rms_m = 0.0;
};

struct RigidFit {
  bool valid = false;                 ///< at least one candidate and enough pairs
  RigidBias bias;                     ///< the result (refined unless refine = false)
  RigidBias ga_bias;                  ///< the GA's choice
  double ga_fitness = 0.0;
  std::size_t ga_nearest_candidate = 0;
  int ga_generations = 0;
  std::vector<TrackCandidate> candidates;
  /// Parameters θ = (δω [rad, 3], δt [m, 3]) of a left perturbation of the estimate:
  /// R = exp(δω)·R̂, t = t̂ + δt. `covariance` = robust (Huber sandwich) covariance, floored at
  /// `crlb` = inverse Fisher information of the pairs with the estimated per-axis noise.
  RigidMatrix covariance = RigidMatrix::Zero();
  RigidMatrix crlb = RigidMatrix::Zero();
  Vec3 noise_sigma_m = Vec3::Zero();  ///< estimated per-axis (E, N, U) noise, m
  std::size_t tracks_used = 0;
  std::size_t pairs_used = 0;
  int refine_iterations = 0;
};

/// One coarse bias per track cloud with ≥ min_track_points points (RANSAC → ICP), in cloud order.
std::vector<TrackCandidate> rigid_candidates(std::span<const TrackCloud> clouds,
                                             const RigidEstimatorConfig& config, const Prior& prior);

/// GA over `candidates`, with its fitness and the ML refit on `pairs` (normally the pairs of the
/// tracks the candidates came from; the model choice passes its training part).
RigidFit fit_rigid_bias(const PairSubset& pairs, std::span<const TrackCandidate> candidates,
                        const RigidEstimatorConfig& config, const Prior& prior);

/// The ML refit (`refine`) of an earlier fit's bias on other pairs (e.g. all pairs after a fit on
/// a training part), with covariance/CRLB there; GA fields and candidates are kept from `start`.
/// With refine = false only the covariance/CRLB are re-evaluated at start.bias.
RigidFit refit_rigid_bias(const PairSubset& pairs, const RigidFit& start,
                          const RigidEstimatorConfig& config);

/// The whole pipeline on `pairs`.
RigidFit fit_rigid_bias(const PairSubset& pairs, const RigidEstimatorConfig& config,
                        const Prior& prior);

}  // namespace radreg
