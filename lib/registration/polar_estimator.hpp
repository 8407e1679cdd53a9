// The polar bias (beyond the paper): range offset, range gain, azimuth offset, elevation offset and
// time-stamp offset (types/bias.hpp: PolarBias, geo/correction.hpp: distort/correct), estimated
// jointly from the matched pairs.
//
// Model, for pair i with ADS-B position a_i and velocity v_i at the reported plot time:
//   truth at the true plot time  p_i = a_i − Δt·v_i        (reported = true time + Δt)
//   range_i     = g·|p_i| + r₀ + ε_r          ε_r  ~ N(0, σ_r²)
//   azimuth_i   = az(p_i) + α₀ + ε_a          ε_a  ~ N(0, σ_a²)
//   elevation_i = el(p_i) + ε₀ + ε_e          ε_e  ~ N(0, σ_e²)
// Estimator: robust weighted nonlinear least squares — Gauss–Newton with Huber IRLS weights
// (k = huber_k, on residuals normalised by the per-axis σ), the three σ re-estimated from the
// residuals (1.4826·MAD, on ≤ 1024 strided pairs while iterating, ≤ 8192 for the final σ̂) at
// every iteration; the first iteration is plain least squares from the prior mean. All five
// parameters are solved for at once, in coordinates normalised by the prior scale
// (PolarPriorScale), so the information matrix is well conditioned and comparable. Coarse to
// fine: iterations on a strided subsample of ≤ 4096 pairs first, then on all pairs from there.
// Only Δt enters nonlinearly; the model is linearised in Δt about a reference that is recomputed
// exactly whenever Δt has moved enough for the second-order term to matter (≥ 1e-8 rad).
//
// Uncertainty: `crlb` = inverse Fisher information Σ Jᵢᵀ diag(1/σ̂²) Jᵢ of the free parameters
// (the model Jacobian at the estimate, the estimated noise): the Cramér–Rao bound of an unbiased
// estimator with these data. `covariance` = the Huber M-estimator's sandwich A⁻¹BA⁻¹, floored at
// the CRLB (robust.hpp: floor_to_bound) — the estimate can never be claimed better than the bound.
//
// Observability: in normalised coordinates a direction of the information matrix whose
// eigenvalue λ gives a data-only standard deviation 1/√λ > `unobservable_ratio` (i.e. the data pin
// that combination down to less than that share of its prior scale) is unobservable; the free
// parameter with the largest component in that eigenvector is held at its prior mean, and the
// test repeats on the rest (e.g. gain when every target is at one range: gain and offset only
// enter as g·R + r₀; time offset when nothing moves). Checked with the nominal noise before the
// fit and again with the estimated noise after it. A held parameter reports the prior mean, its
// `covariance` and `crlb` diagonal = prior scale² (nothing learnt), zero cross terms.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include "registration/pair_subset.hpp"
#include "registration/prior.hpp"
#include "types/bias.hpp"
#include "types/pairs.hpp"

namespace radreg {

using PolarVector = Eigen::Matrix<double, kPolarParams, 1>;
using PolarMatrix = Eigen::Matrix<double, kPolarParams, kPolarParams>;

struct PolarEstimatorConfig {
  int max_iterations = 20;
  double huber_k = 1.345;
  double tolerance = 0.05;           ///< stop when every step < this × its standard error
  double unobservable_ratio = 0.5;
  /// false = hold that parameter at its prior mean regardless of the data.
  std::array<bool, kPolarParams> estimate = {true, true, true, true, true};
  std::size_t max_pairs = 0;         ///< strided subsample (0: all)
  std::optional<PolarBias> initial;  ///< warm start (default: the prior mean)
};

struct PolarFit {
  bool valid = false;                ///< enough pairs and a solvable system
  PolarBias bias;
  std::array<bool, kPolarParams> held = {};  ///< held at the prior (unobservable or by config)
  /// Units (m, 1, deg, deg, s), order PolarParam.
  PolarMatrix covariance = PolarMatrix::Zero();
  PolarMatrix crlb = PolarMatrix::Zero();
  /// √(CRLB_ii)/prior scale_i of each parameter with all five free (≥ 1e6 when singular): how
  /// well the data alone determine it, relative to the prior.
  PolarVector relative_bound = PolarVector::Zero();
  double range_sigma_m = 0.0;        ///< estimated noise, 1σ
  double azimuth_sigma_deg = 0.0;
  double elevation_sigma_deg = 0.0;
  double downweighted_share = 0.0;   ///< share of residual components outside ±huber_k
  int iterations = 0;
  bool converged = false;
  std::size_t pairs_used = 0;
};

PolarFit estimate_polar_bias(const PairSubset& pairs, const Prior& prior,
                             const PolarEstimatorConfig& config = {});

/// Predicted radar measurement of one pair under `bias` (the model above, noise-free), with
/// angles in degrees; used by tests and by model scoring.
Polar predict_polar(const MatchedPair& pair, const PolarBias& bias);

/// The Jacobian the estimator uses: d(range m, azimuth rad, elevation rad)/d(r₀ m, g, α₀ rad,
/// ε₀ rad, Δt s) of predict_polar at `bias` (internal units: angles in radians). Exposed for its
/// finite-difference test.
Eigen::Matrix<double, 3, kPolarParams> polar_model_jacobian(const MatchedPair& pair, const PolarBias& bias);

}  // namespace radreg
