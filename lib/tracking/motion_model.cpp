#include "tracking/motion_model.hpp"

#include <cmath>
#include <numbers>

namespace radreg {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// Below this |ω·T| (rad) the CT coefficients are evaluated by their Taylor series (through the
// (ωT)⁸ terms): the exact expressions lose digits to cancellation (ωT − sin ωT ~ (ωT)³/6).
// At the threshold the series' truncation and the exact branch's rounding are both ~1e-14 relative.
constexpr double kSeriesBelow = 0.1;

// Coefficients of the CT transition and noise over dt for rate w (rad/s):
//   sw = sin(a)/w, cw = (1 − cos a)/w, s = sin a, c = cos a,         a = w·dt
//   pp = 2(a − s)/w³, pv = (1 − c)/w², anti = (a − s)/w²   (to be multiplied by q)
struct CtCoefficients {
  double sw, cw, s, c, pp, pv, anti;
};

CtCoefficients ct_coefficients(double w, double dt) {
  const double a = w * dt;
  CtCoefficients k;
  if (std::abs(a) < kSeriesBelow) {
    const double a2 = a * a, a4 = a2 * a2, a6 = a4 * a2, a8 = a4 * a4;
    const double sin_a = 1.0 - a2 / 6.0 + a4 / 120.0 - a6 / 5040.0 + a8 / 362880.0;  // sin(a)/a
    const double cos_a = 0.5 - a2 / 24.0 + a4 / 720.0 - a6 / 40320.0 + a8 / 3628800.0; // (1−cos a)/a²
    k.s = a * sin_a;
    k.c = 1.0 - a2 * cos_a;
    k.sw = dt * sin_a;
    k.cw = dt * a * cos_a;
    k.pp = dt * dt * dt * (1.0 / 3.0 - a2 / 60.0 + a4 / 2520.0 - a6 / 181440.0 + a8 / 19958400.0);
    k.pv = dt * dt * cos_a;
    k.anti =
        dt * dt * a * (1.0 / 6.0 - a2 / 120.0 + a4 / 5040.0 - a6 / 362880.0 + a8 / 39916800.0);
    return k;
  }
  k.s = std::sin(a);
  k.c = std::cos(a);
  k.sw = k.s / w;
  k.cw = (1.0 - k.c) / w;
  k.pp = 2.0 * (a - k.s) / (w * w * w);
  k.pv = (1.0 - k.c) / (w * w);
  k.anti = (a - k.s) / (w * w);
  return k;
}
}  // namespace

Cov6 transition_matrix(const MotionModel& m, double dt) {
  const CtCoefficients k = ct_coefficients(m.turn_rate_dps * kDeg, dt);
  Cov6 f = Cov6::Identity();
  f(2, 5) = dt;
  f(0, 3) = k.sw;  f(0, 4) = -k.cw;
  f(1, 3) = k.cw;  f(1, 4) = k.sw;
  f(3, 3) = k.c;   f(3, 4) = -k.s;
  f(4, 3) = k.s;   f(4, 4) = k.c;
  return f;
}

Cov6 process_noise(const MotionModel& m, double dt) {
  const CtCoefficients k = ct_coefficients(m.turn_rate_dps * kDeg, dt);
  const double qh = m.q_horizontal, qv = m.q_vertical;
  Cov6 q = Cov6::Zero();
  q(0, 0) = q(1, 1) = qh * k.pp;
  q(3, 3) = q(4, 4) = qh * dt;
  q(0, 3) = q(3, 0) = qh * k.pv;
  q(1, 4) = q(4, 1) = qh * k.pv;
  q(0, 4) = q(4, 0) = qh * k.anti;
  q(1, 3) = q(3, 1) = -qh * k.anti;
  q(2, 2) = qv * dt * dt * dt / 3.0;
  q(2, 5) = q(5, 2) = qv * dt * dt / 2.0;
  q(5, 5) = qv * dt;
  return q;
}

void predict_state(const MotionModel& m, double dt, State6& x, Cov6& P) {
  const Cov6 f = transition_matrix(m, dt);
  const State6 x_new = f * x;
  x = x_new;
  Cov6 fp;
  fp.noalias() = f * P;
  P.noalias() = fp * f.transpose();
  P += process_noise(m, dt);
  P = 0.5 * (P + P.transpose()).eval();
}

}  // namespace radreg
