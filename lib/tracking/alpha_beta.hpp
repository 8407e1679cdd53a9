// α-β filter baseline (paper §3: the "Alpha-beta" method of the comparison), per ENU axis with
// fixed gains, on converted polar measurements z = polar_to_enu(measurement) (no covariance: the
// α-β filter has none). Conventions: types/samples.hpp.
//
//   predict   x⁻ = x + T·v
//   residual  r = z − x⁻
//   update    x = x⁻ + α·r,   v = v + (β/T)·r          (per axis, T = time since the last plot)
//
// Gains: configured directly, or from Kalata's tracking index λ = σ_a·T²/σ_m (σ_a: white
// piecewise-constant acceleration, m/s²; σ_m: measurement noise, m; T: nominal period, s), the
// steady state of the corresponding Kalman filter:
//   α = (−(λ² + 8λ) + (λ + 4)·√(λ² + 8λ)) / 8,   β = (λ² + 4λ − λ·√(λ² + 8λ)) / 4.
// Start (expanding memory): the n-th plot (n = 1, 2, ...) uses the least-squares straight-line
// gains α_n = 2(2n − 1)/(n(n + 1)), β_n = 6/(n(n + 1)) until they fall below the fixed gains, per
// axis: α = max(α_n, α_axis), β = max(β_n, β_axis). The first plot sets the position (velocity 0),
// the second the velocity by differencing (α_2 = β_2 = 1). Without this the velocity error of a
// two-point start decays in ~1/β plots, hundreds for the small gains of straight flight.
// Out-of-order plots (t < time()) are rejected (kRejected, state untouched); t == time() is
// treated as a repeated plot and averaged in with gain α (velocity untouched).
#pragma once

#include "geo/frames.hpp"
#include "tracking/kalman.hpp"
#include "types/samples.hpp"

namespace radreg {

struct AlphaBetaGains {
  Vec3 alpha = Vec3::Constant(0.5); ///< position gain per ENU axis, (0, 1]
  Vec3 beta = Vec3::Constant(0.2);  ///< velocity gain per ENU axis, (0, 2)
};

/// Kalata's steady-state gains for tracking index λ = σ_a T² / σ_m (λ > 0). Returns {α, β}.
void alpha_beta_from_tracking_index(double lambda, double& alpha, double& beta);

/// Per-axis gains from the acceleration σ (m/s², horizontal and vertical), the nominal period T and
/// the measurement σ per ENU axis (metres; e.g. the square roots of a typical R's diagonal).
AlphaBetaGains alpha_beta_gains(double sigma_accel_horizontal, double sigma_accel_vertical,
                                double period_s, const Vec3& sigma_measurement_m);

class AlphaBetaFilter {
 public:
  explicit AlphaBetaFilter(const AlphaBetaGains& gains = {});

  bool initialized() const { return plots_ > 0; }
  /// First plot: position = z, velocity 0.
  void init(Time t, const Polar& z);
  /// Next plot at t ≥ time(). Returns the residual norm |z − x⁻| (m), or kRejected.
  double update(Time t, const Polar& z);
  /// The same with a Measurement: the α-β filter has no covariance, so the noise is not used.
  void init(const Measurement& m) { init(m.time, m.polar); }
  double update(const Measurement& m) { return update(m.time, m.polar); }

  Time time() const { return t_; }
  Vec3 position() const { return x_; }
  Vec3 velocity() const { return v_; }
  /// [e, n, u, ve, vn, vu], as the Kalman filters.
  State6 state() const;
  const AlphaBetaGains& gains() const { return gains_; }

 private:
  AlphaBetaGains gains_;
  int plots_ = 0;
  Time t_ = 0.0;
  Vec3 x_ = Vec3::Zero();
  Vec3 v_ = Vec3::Zero();
};

}  // namespace radreg
