// Motion models of the tracking filters ("transition models" in Stone Soup's vocabulary), all on
// the same state as CvFilter (tracking/kalman.hpp): x = [e, n, u, ve, vn, vu] in the radar-centred
// ENU frame (metres, m/s).
//
// One family covers every model of the IMM's set: a coordinated turn (CT) with a known, fixed turn
// rate ω in the horizontal plane, constant velocity in the vertical, continuous white-noise
// acceleration (spectral densities q_horizontal on east/north, q_vertical on up, m²/s³). ω = 0 is
// the constant-velocity model (transition and noise reduce exactly to cv_transition and
// cv_process_noise). With ω fixed the model is linear in the state, so every model of a set shares
// the same state space and the IMM mixes them exactly; the noise makes it a *nearly* coordinated
// turn. Sign: ω > 0 turns counter-clockwise seen from above (a left turn; right-hand rule about the
// up axis); the heading (clockwise from north, like azimuth) then decreases at ω.
//
//   horizontal, with s = sin ωT, c = cos ωT:
//     e' = e + (s·ve − (1−c)·vn)/ω      ve' = c·ve − s·vn
//     n' = n + ((1−c)·ve + s·vn)/ω      vn' = s·ve + c·vn
//   process noise, exact integral of the CWNA through the CT dynamics (per horizontal axis pair):
//     Q_pp = q·2(ωT − s)/ω³ · I,  Q_vv = q·T · I,
//     Q_pv = q/ω² · [[1−c, ωT−s], [−(ωT−s), 1−c]]   (rows e,n; columns ve,vn)
#pragma once

#include "tracking/kalman.hpp"

namespace radreg {

struct MotionModel {
  double turn_rate_dps = 0.0; ///< ω, degrees per second, > 0 counter-clockwise (left turn)
  double q_horizontal = 1.0;  ///< CWNA spectral density on east and north, m²/s³
  double q_vertical = 0.1;    ///< CWNA spectral density on up, m²/s³
};

/// Transition matrix F of `m` over dt seconds.
Cov6 transition_matrix(const MotionModel& m, double dt);
/// Process-noise covariance Q of `m` over dt seconds (exact for the CT dynamics, see above).
Cov6 process_noise(const MotionModel& m, double dt);
/// x ← F x, P ← F P Fᵀ + Q (no allocation).
void predict_state(const MotionModel& m, double dt, State6& x, Cov6& P);

}  // namespace radreg
