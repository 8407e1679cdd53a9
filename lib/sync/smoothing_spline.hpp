// Natural cubic splines of a 3-D path through (or near) time-stamped points: the interpolating
// spline and the cubic smoothing spline (Reinsch 1967), with one smoothing weight for the three
// axes. Pure computation; times in seconds (radreg Time or any origin), positions in the
// caller's Cartesian frame (radreg: radar-local ENU, metres).
//
// The smoothing spline with weight λ (s³) is, per axis x, y, z, the function f minimising
//     Σ_i (y_i − f(t_i))²  +  λ ∫ f''(t)² dt          (t over [t_1, t_n])
// — a natural cubic spline with knots at the data times (Reinsch; Green & Silverman 1994, §2.3):
// with h_i = t_{i+1} − t_i, Q the n × (n−2) second-difference matrix (q_{i−1,i} = 1/h_{i−1},
// q_{i,i} = −1/h_{i−1} − 1/h_i, q_{i+1,i} = 1/h_i) and R the (n−2) × (n−2) tridiagonal matrix
// (r_{i,i} = (h_{i−1} + h_i)/3, r_{i,i+1} = h_i/6), the second derivatives γ at the interior
// knots solve (R + λ QᵀQ) γ = Qᵀ y and the knot values are f = y − λ Q γ. λ = 0 is the
// interpolating natural spline, λ → ∞ the least-squares straight line. The same λ on the three
// axes makes the result independent of the Cartesian frame (the criterion summed over the axes is
// Σ|y_i − f(t_i)|² + λ ∫|f''|², invariant under rotations and translations).
//
// Reinsch's constrained form (`smoothing_spline_within`): the smoothest such spline (least
// ∫|f''|²) whose RMS 3-D residual sqrt(Σ|y_i − f(t_i)|² / n) is at most a tolerance. The residual
// grows monotonically with λ from 0 (interpolation) to that of the least-squares line, so the
// answer is the interpolating spline at tolerance 0, the least-squares line when its own residual
// is within the tolerance, and otherwise the spline whose residual EQUALS the tolerance, its λ
// found by bisection on log λ.
#pragma once

#include <Eigen/Core>

#include <span>
#include <vector>

namespace radreg {

/// A natural cubic spline of a 3-D path: value f(t_i) and second derivative f''(t_i) at each
/// knot (f'' = 0 at both ends), cubic in between. With fewer than 3 knots it is the straight
/// line (one knot: a constant). Outside [t_1, t_n] the end pieces are extended.
struct CubicSpline3 {
  std::vector<double> t;                ///< knot times, s, strictly increasing
  std::vector<Eigen::Vector3d> value;   ///< f(t_i), caller's units (m)
  std::vector<Eigen::Vector3d> second;  ///< f''(t_i), m/s²

  Eigen::Vector3d position(double x) const;      ///< f(x), m; requires at least one knot
  Eigen::Vector3d velocity(double x) const;      ///< f'(x), m/s
  Eigen::Vector3d acceleration(double x) const;  ///< f''(x), m/s² (piecewise linear)
  /// ∫ |f''(t)|² dt over [t_1, t_n] (m²/s³), summed over the three axes.
  double roughness() const;
};

/// The interpolating natural cubic spline through (t_i, y_i); t strictly increasing.
CubicSpline3 natural_spline(std::span<const double> t, std::span<const Eigen::Vector3d> y);

/// The smoothing spline of weight `lambda` (s³, >= 0; +infinity: the least-squares line).
/// Throws std::invalid_argument for mismatched sizes or times that do not increase.
CubicSpline3 smoothing_spline(std::span<const double> t, std::span<const Eigen::Vector3d> y,
                              double lambda);

struct SmoothingFit {
  CubicSpline3 spline;
  double lambda = 0.0;      ///< the weight used, s³ (0: interpolating; +infinity: the line)
  double rms_m = 0.0;       ///< RMS 3-D residual sqrt(Σ|y_i − f(t_i)|² / n), m
  int iterations = 0;       ///< bisection steps taken
};

struct SmoothingOptions {
  /// The bisection stops when |rms − tolerance| <= rel_tolerance × tolerance, or when the
  /// bracket [λ_lo, λ_hi] is narrower than that ratio (λ_hi/λ_lo − 1), or after max_iterations.
  double rel_tolerance = 1e-9;
  int max_iterations = 200;
};

/// Reinsch's smoothing spline: the smoothest natural cubic spline with RMS 3-D residual at most
/// `tolerance_m` (see the header comment). tolerance_m <= 0 gives natural_spline(t, y) exactly.
SmoothingFit smoothing_spline_within(std::span<const double> t, std::span<const Eigen::Vector3d> y,
                                     double tolerance_m, const SmoothingOptions& options = {});

/// RMS 3-D residual of `s` at the data points (m).
double rms_residual(const CubicSpline3& s, std::span<const double> t,
                    std::span<const Eigen::Vector3d> y);

}  // namespace radreg
