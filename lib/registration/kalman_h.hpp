// Baseline [7]: real-time Kalman registration that estimates a transform H from the aircraft seen
// in the same time slice, updated sequentially slice by slice (one slice ≈ one scan).
//
// State: the rigid bias measured = R·true + t (types/bias.hpp) as an error-state Kalman filter on
// (δω, δt) — a left perturbation R = exp(δω)·R̂, t = t̂ + δt — with a random-walk process model
// (the bias drifts slowly). Measurement of pair i: z_i = m_i − (R̂·a_i + t̂) with m_i the radar's ENU
// position, a_i the ADS-B position; H_i = [−[R̂a_i]×, I]; noise R_i = the radar's nominal polar
// accuracy (Prior) mapped to ENU through the polar Jacobian at the plot, plus the Prior's
// Cartesian term. All pairs of one slice update together (information form: the same as
// sequential per-pair updates of a linear model), after which the error state is folded into
// (R̂, t̂). Pairs whose normalised innovation squared exceeds `gate_chi2` are rejected.
// Internally the rotation is scaled by 100 km so the covariance is well conditioned.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>

#include "registration/prior.hpp"
#include "registration/rigid_fit.hpp"
#include "types/bias.hpp"
#include "types/pairs.hpp"

namespace radreg {

struct KalmanHConfig {
  double slice_s = 4.0;                          ///< length of a time slice (≈ scan period), s
  double rotation_noise_rad_per_sqrt_s = 1e-8;   ///< random-walk drift of the rotation
  double translation_noise_m_per_sqrt_s = 0.01;  ///< random-walk drift of the translation
  double gate_chi2 = 25.0;                       ///< NIS gate per pair (3 degrees of freedom)
};

class KalmanHRegistration {
 public:
  explicit KalmanHRegistration(const Prior& prior, const KalmanHConfig& config = {});

  /// Predicts the state to `time` and updates it with the pairs of one slice.
  void update(Time time, std::span<const MatchedPair> slice);

  RigidBias bias() const { return {rot_, tr_}; }
  /// Covariance of (δω rad, δt m), left perturbation of bias().
  RigidMatrix covariance() const;
  std::size_t slices() const { return slices_; }
  std::size_t pairs_used() const { return used_; }
  std::size_t pairs_rejected() const { return rejected_; }

 private:
  Prior prior_;
  KalmanHConfig cfg_;
  Mat3 rot_ = Mat3::Identity();
  Vec3 tr_ = Vec3::Zero();
  RigidMatrix p_;  ///< covariance of (L·δω, δt), L = 100 km
  bool started_ = false;
  Time last_ = 0.0;
  std::size_t slices_ = 0, used_ = 0, rejected_ = 0;
};

struct KalmanHResult {
  RigidBias bias;
  RigidMatrix covariance = RigidMatrix::Zero();
  std::size_t slices = 0, pairs_used = 0, pairs_rejected = 0;
};

/// Runs the filter over `pairs` in time order, one update per slice of `config.slice_s`.
KalmanHResult kalman_h_register(std::span<const MatchedPair> pairs, const Prior& prior,
                                const KalmanHConfig& config = {});

}  // namespace radreg
