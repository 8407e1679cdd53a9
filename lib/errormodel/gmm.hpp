// One-dimensional Gaussian mixture p(x) = sum_k w_k N(x; mu_k, sigma_k^2) fitted by EM
// (method.md §1.3: the residual histogram is not normal; several components = several error
// sources, systematic plus random). K is chosen by BIC among k_min..k_max (default 1-4; the
// paper leaves K open).
//
// Robustness and determinism:
//   * data are sorted first, so the fit does not depend on the input order;
//   * initialisation per restart: restart 0 puts the means at the K quantiles (i + 1/2)/K;
//     further restarts use k-means++ seeding (first centre uniform, next ones with probability
//     proportional to the squared distance to the nearest chosen centre) from a fixed,
//     platform-independent generator seeded by `seed` — the best log-likelihood wins;
//   * variance floor: sigma_k >= max(min_sigma, min_sigma_fraction x MAD-sigma of the data), so
//     a component cannot collapse onto one outlier or a cluster of identical values (which would
//     make the likelihood unbounded);
//   * a component whose weight falls below 1e-9 is kept (weight ~0) rather than producing NaN.
// BIC = -2 log L + (3K - 1) ln n (K weights summing to one, K means, K variances).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace radreg {

/// A fitted mixture, components sorted by mean.
struct GaussianMixture1d {
  std::vector<double> weights;  ///< sum to 1
  std::vector<double> means;
  std::vector<double> sigmas;   ///< standard deviations (> 0)

  int k() const { return static_cast<int>(weights.size()); }
  double pdf(double x) const;
  double log_pdf(double x) const;
};

struct GmmFit {
  GaussianMixture1d mixture;
  double log_likelihood = 0.0;  ///< natural log, summed over the data
  double bic = 0.0;
  int iterations = 0;           ///< EM iterations of the winning restart
  bool converged = false;
  std::size_t n = 0;            ///< finite data points used
};

struct GmmConfig {
  int k_min = 1;
  int k_max = 4;
  int restarts = 4;                 ///< initialisations per K (1 quantile + k-means++ ones)
  std::uint64_t seed = 1;
  int max_iterations = 300;
  double tolerance = 1e-7;          ///< stop when the mean log-likelihood per point changes less
                                    ///< than this (1e-7 x n is far below any BIC difference)
  double min_sigma = 0.0;           ///< absolute variance floor (as a standard deviation)
  double min_sigma_fraction = 0.01; ///< floor relative to the data's MAD-sigma
};

/// EM fit with exactly k components (1 <= k <= 16, clamped; at most n) on the finite values of x.
/// n = 0: empty mixture.
GmmFit fit_gmm(std::span<const double> x, int k, const GmmConfig& config = {});

struct GmmSelection {
  GmmFit best;               ///< lowest BIC
  std::vector<GmmFit> fits;  ///< one per K, k_min..k_max (K > n skipped)
  std::vector<double> bic;   ///< BIC per K, same order as fits
  int k = 0;                 ///< K of the best fit
};

/// Fits K = k_min..k_max and picks the lowest BIC.
GmmSelection select_gmm(std::span<const double> x, const GmmConfig& config = {});

}  // namespace radreg
