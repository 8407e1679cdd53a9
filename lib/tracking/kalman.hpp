// Constant-velocity (CV) Kalman filter in the radar-centred ENU frame, fed polar measurements
// (paper §2.2, the baseline model of the IMM). Conventions: types/samples.hpp.
//
// State    x = [e, n, u, ve, vn, vu]ᵀ   (ENU position in metres, ENU velocity in m/s)
// Dynamics x(t+dt) = F x(t) + w,  F = [I dt·I; 0 I]
// Process noise: continuous white-noise acceleration (CWNA), spectral density q (m²/s³) per axis,
//   q_horizontal for east and north, q_vertical for up:
//   Q_axis = q · [dt³/3  dt²/2; dt²/2  dt]
// Measurement: converted-measurement form (tracking/measurement.hpp):
//   z = polar_to_enu(measurement), R = J·diag(σ_r², σ_az², σ_el²)·Jᵀ, J = polar_to_enu_jacobian
//   (angles in radians in J and in the σ's), H = [I 0].
// Update in Joseph form (P stays symmetric positive definite).
//
// Time handling and out-of-order measurements:
//   * predict(t) with t > time() moves the filter to t; t == time() is a no-op (several plots at
//     one time are fine); t < time() is an out-of-order request: the state is NOT changed and the
//     next update() is rejected (returns kRejected, state untouched). The flag is cleared by that
//     update, by a later valid predict(), or by init().
//   * update(t, z, noise) does predict(t) + update(z, noise) in one call, with the same rule.
//   * update() on a filter that was never initialised returns kRejected and does nothing.
// No heap allocation: fixed-size Eigen types only.
#pragma once

#include <Eigen/Core>

#include "tracking/measurement.hpp"
#include "types/samples.hpp"

namespace radreg {

struct CvConfig {
  double q_horizontal = 1.0;                 ///< CWNA spectral density, east & north, m²/s³
  double q_vertical = 0.1;                   ///< CWNA spectral density, up, m²/s³
  double init_speed_sigma_mps = 150.0;       ///< initial σ of ve and vn (velocity starts at 0), m/s
  double init_vertical_speed_sigma_mps = 20.0; ///< initial σ of vu, m/s
};

using State6 = Eigen::Matrix<double, 6, 1>;
using Cov6 = Eigen::Matrix<double, 6, 6>;

/// Returned by update() when the measurement was rejected (out of order / not initialised).
inline constexpr double kRejected = -1.0;

/// CV transition matrix F(dt) for the state [e, n, u, ve, vn, vu].
Cov6 cv_transition(double dt);
/// CWNA process-noise covariance Q(dt) for the same state (q's in m²/s³).
Cov6 cv_process_noise(double dt, double q_horizontal, double q_vertical);
/// Initial state and covariance from one measurement: position z with covariance R, velocity 0
/// with σ = init speed sigmas (horizontal, vertical), no position/velocity correlation.
void cv_initial(const ConvertedMeasurement& m, double speed_sigma_mps,
                double vertical_speed_sigma_mps, State6& x, Cov6& P);
/// Kalman update of (x, P) with a position measurement (H = [I 0]) in Joseph form.
/// Returns the NIS νᵀS⁻¹ν; also writes the log-likelihood log N(ν; 0, S) if log_lik != nullptr.
double position_update(State6& x, Cov6& P, const ConvertedMeasurement& m,
                       double* log_lik = nullptr);
/// NIS of a measurement against (x, P) without updating (for gating).
double position_nis(const State6& x, const Cov6& P, const ConvertedMeasurement& m);

class CvFilter {
 public:
  explicit CvFilter(CvConfig cfg = {});

  bool initialized() const { return initialized_; }
  /// Starts the filter at time t: position from z (covariance R), velocity 0 with the init sigmas.
  void init(Time t, const Polar& z, const MeasurementNoise& noise);
  /// Predicts to time t (no-op if t == time(); if t < time(), see the header comment).
  void predict(Time t);
  /// Updates at the current time(). Returns the NIS (≥ 0), or kRejected (< 0).
  double update(const Polar& z, const MeasurementNoise& noise);
  /// predict(t) then update(z, noise). Returns the NIS, or kRejected if t < time().
  double update(Time t, const Polar& z, const MeasurementNoise& noise);
  /// NIS the measurement would have after predicting to t, state untouched (gating).
  /// Returns kRejected when not initialised or t < time().
  double nis(Time t, const Polar& z, const MeasurementNoise& noise) const;
  /// Adds process noise beyond the configured one over dt (q's in m²/s³) to the current
  /// covariance: after predict(), a manoeuvre the CV model does not expect (the tracker's
  /// manoeuvre gate), so that the velocity re-converges at once.
  void add_process_noise(double dt, double q_horizontal, double q_vertical);
  /// NIS the measurement would have after predict(t) plus add_process_noise(t − time(), q_h, q_v).
  double nis_with_extra_noise(Time t, const Polar& z, const MeasurementNoise& noise, double q_horizontal,
                              double q_vertical) const;
  /// The same with a Measurement (tracking/filter.hpp's interface).
  void init(const Measurement& m) { init(m.time, m.polar, m.noise); }
  double update(const Measurement& m) { return update(m.time, m.polar, m.noise); }

  Time time() const { return t_; }
  const State6& state() const { return x_; }
  const Cov6& covariance() const { return P_; }
  const CvConfig& config() const { return cfg_; }
  Vec3 position() const { return x_.head<3>(); }
  Vec3 velocity() const { return x_.tail<3>(); }

 private:
  CvConfig cfg_;
  bool initialized_ = false;
  bool reject_next_ = false;
  Time t_ = 0.0;
  State6 x_ = State6::Zero();
  Cov6 P_ = Cov6::Identity();
};

}  // namespace radreg
