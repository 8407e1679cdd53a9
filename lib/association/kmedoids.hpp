// K-Medoids clustering (method.md §1.2 step 2): partition points into k clusters, each
// represented by one of the points (its medoid), minimising the total distance (not squared) of
// the points to their medoids. Medoids and an L1-type cost make it robust to outliers, which is
// why the paper prefers it to k-means.
//
// Algorithm: initial medoids by PAM BUILD (greedy, deterministic) or drawn at random from a seed
// (the paper's "random initial medoids"), then the SWAP phase of FasterPAM (Schubert &
// Rousseeuw 2021): for every non-medoid candidate, the best medoid to replace is found in O(n)
// using the nearest/second-nearest distances, and a swap is taken as soon as it lowers the total
// distance ("eager"), until a full pass over the candidates finds no improving swap. The result
// is a local optimum of the PAM objective, as PAM's own SWAP gives.
//
// Determinism: the points are first put in a canonical order (lexicographic on coordinates) and
// the whole algorithm runs in that order, so for a given seed the result does not depend on the
// order in which the points are given (points with identical coordinates are interchangeable).
// Distances are Euclidean; scale the coordinates beforehand for a weighted metric.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace radreg {

enum class KMedoidsInit {
  kBuild,   ///< PAM BUILD: greedy, deterministic, usually close to the optimum (default)
  kRandom,  ///< k distinct points drawn from `seed` (the paper's random initial medoids)
};

struct KMedoidsOptions {
  KMedoidsInit init = KMedoidsInit::kBuild;
  std::uint64_t seed = 0x5eedULL;  ///< used by kRandom only
  int max_passes = 100;            ///< cap on full passes over the candidates in SWAP
};

struct KMedoidsResult {
  /// Indices (into the input) of the k medoids, ordered by the medoids' canonical
  /// (lexicographic) order of coordinates, so the list itself is input-order independent.
  std::vector<std::size_t> medoids;
  /// labels[i] = position in `medoids` of the cluster of input point i (its nearest medoid).
  std::vector<int> labels;
  double total_distance = 0.0;  ///< sum over points of the distance to their medoid
  int swaps = 0;                ///< swaps performed in the SWAP phase
  int passes = 0;               ///< full passes over the candidates
};

/// Clusters the columns of `points` (d x n, one point per column) into k clusters.
/// k is clamped to [1, n]; n = 0 gives an empty result.
KMedoidsResult kmedoids(const Eigen::Ref<const Eigen::MatrixXd>& points, int k,
                        const KMedoidsOptions& options = {});

/// Same on a precomputed symmetric distance matrix (n x n, zero diagonal). Runs in the given
/// order (no canonical reordering: there are no coordinates to order by).
KMedoidsResult kmedoids_from_distances(const Eigen::Ref<const Eigen::MatrixXd>& distances, int k,
                                       const KMedoidsOptions& options = {});

}  // namespace radreg
