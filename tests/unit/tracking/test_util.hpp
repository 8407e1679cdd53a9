// Helpers shared by the tracking unit tests: truth simulation in the radar's ENU frame, polar
// measurement noise, and χ² bounds.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "geo/frames.hpp"
#include "tracking/kalman.hpp"

namespace radreg::test {

/// Wilson–Hilferty approximation of the χ² quantile with k degrees of freedom at the standard
/// normal quantile z (e.g. z = ±1.959964 for the two-sided 95 % bounds). Accurate to < 0.1 % for
/// k ≥ 30.
inline double chi2_quantile(double k, double z) {
  const double a = 2.0 / (9.0 * k);
  const double b = 1.0 - a + z * std::sqrt(a);
  return k * b * b * b;
}

/// A noisy polar measurement of the ENU position `truth`.
inline Polar measure(const Vec3& truth, const MeasurementNoise& n, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Polar p = enu_to_polar(truth);
  p.range_m += n.range_sigma_m * g(rng);
  p.azimuth_deg = wrap_360(p.azimuth_deg + n.azimuth_sigma_deg * g(rng));
  p.elevation_deg += n.elevation_sigma_deg * g(rng);
  return p;
}

/// One step of the CWNA model (the filter's own model) on a truth state, with sampled noise.
inline State6 cwna_step(const State6& x, double dt, double qh, double qv, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  const Cov6 q = cv_process_noise(dt, qh, qv);
  const Cov6 l = Eigen::LLT<Cov6>(q).matrixL();
  State6 w;
  for (int i = 0; i < 6; ++i) w(i) = g(rng);
  return cv_transition(dt) * x + l * w;
}

/// Deterministic coordinated turn (constant speed, turn rate omega in rad/s, positive = counter-
/// clockwise seen from above, i.e. a left turn) of the horizontal part; vertical at constant rate.
inline State6 turn_step(const State6& x, double dt, double omega) {
  State6 y = x;
  if (std::abs(omega) < 1e-12) {
    y.head<3>() += dt * x.tail<3>();
    return y;
  }
  const double s = std::sin(omega * dt), c = std::cos(omega * dt);
  const double ve = x(3), vn = x(4);
  y(0) = x(0) + (s * ve - (1.0 - c) * vn) / omega;
  y(1) = x(1) + ((1.0 - c) * ve + s * vn) / omega;
  y(2) = x(2) + dt * x(5);
  y(3) = c * ve - s * vn;
  y(4) = s * ve + c * vn;
  return y;
}

/// A flight segment at constant turn rate (degrees per second, > 0 = left / counter-clockwise).
struct Segment {
  double duration_s;
  double turn_rate_dps;
};

/// Truth states every `period` seconds (the first at time 0) along the segments, deterministic.
inline std::vector<State6> fly(const State6& start, const std::vector<Segment>& segments,
                               double period) {
  std::vector<State6> out{start};
  State6 x = start;
  for (const Segment& s : segments) {
    const int steps = static_cast<int>(std::lround(s.duration_s / period));
    for (int k = 0; k < steps; ++k) {
      x = turn_step(x, period, s.turn_rate_dps * std::numbers::pi / 180.0);
      out.push_back(x);
    }
  }
  return out;
}

/// Runs filter `f` (CvFilter, ImmFilter, EmaImmFilter: init/update(t, z, noise)/state()) along
/// `truth` sampled every `period` s; calls `each(k, f, truth[k])` after every step.
template <class Filter, class Each>
void run_filter(Filter& f, const std::vector<State6>& truth, double period,
                const MeasurementNoise& noise, std::mt19937_64& rng, Each each) {
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const Time t = 1.6e9 + period * static_cast<double>(k);
    const Polar z = measure(truth[k].head<3>(), noise, rng);
    if (k == 0) f.init(t, z, noise);
    else f.update(t, z, noise);
    each(k, f, truth[k]);
  }
}

/// Normalised estimation error squared of an estimate (x̂, P) against the truth.
inline double nees(const State6& truth, const State6& est, const Cov6& P) {
  const State6 e = est - truth;
  return e.dot(Eigen::LLT<Cov6>(P).solve(e));
}

}  // namespace radreg::test
