// Fixed-interval Rauch–Tung–Striebel (RTS) smoother of a constant-velocity Kalman filter
// (tracking/kalman.hpp's model and conventions), offline: every measurement of a track is known
// before any estimate is made. It is the lower bound radreg-eval's `smoother` method reports —
// what a CV model can do with the future plots as well as the past ones; no causal filter can
// reach it, so it shows how far causal filtering is from the limit.
//
// Forward pass (cv_forward): the CvFilter recursion on converted measurements (any ENU covariance,
// e.g. a Cartesian radar's), keeping every step's prediction x(k|k−1), P(k|k−1), its transition
// F(k) (from step k−1 to k) and the filtered x(k|k), P(k|k). Step 0 is the initialisation
// (cv_initial: position = z, velocity 0 with the init sigmas).
// Backward pass (rts_smooth), for k = N−2 … 0:
//   C(k)   = P(k|k) F(k+1)ᵀ P(k+1|k)⁻¹
//   x(k|N) = x(k|k) + C(k) (x(k+1|N) − x(k+1|k))
//   P(k|N) = P(k|k) + C(k) (P(k+1|N) − P(k+1|k)) C(k)ᵀ
// with x(N−1|N) = x(N−1|N−1). P(k|N) ≤ P(k|k) (in the positive semi-definite order) for every k.
// Measurements at the same time as the previous one are a sequential update (F = I, no noise).
#pragma once

#include <vector>

#include "tracking/kalman.hpp"
#include "tracking/measurement.hpp"

namespace radreg {

/// One measurement of a track for the offline passes.
struct TimedMeasurement {
  Time time = 0.0;
  ConvertedMeasurement m;
};

/// One step of the forward pass and, after rts_smooth, its smoothed estimate.
struct KalmanStep {
  Time time = 0.0;
  State6 x_pred = State6::Zero();  ///< x(k|k−1) (step 0: the initial state)
  Cov6 P_pred = Cov6::Zero();      ///< P(k|k−1)
  Cov6 F = Cov6::Identity();       ///< transition from step k−1 to k (identity for step 0)
  State6 x = State6::Zero();       ///< x(k|k)
  Cov6 P = Cov6::Zero();           ///< P(k|k)
  State6 x_smooth = State6::Zero();  ///< x(k|N), set by rts_smooth
  Cov6 P_smooth = Cov6::Zero();      ///< P(k|N)
};

/// The CV Kalman filter (cfg's q's and init sigmas) forward over measurements in time order (a
/// measurement earlier than its predecessor is skipped). Returns one step per measurement used.
std::vector<KalmanStep> cv_forward(const std::vector<TimedMeasurement>& track, const CvConfig& cfg);

/// The backward RTS pass over steps from cv_forward (or any linear-Gaussian forward pass that
/// filled x_pred, P_pred, F, x, P): fills x_smooth and P_smooth.
void rts_smooth(std::vector<KalmanStep>& steps);

}  // namespace radreg
