#include "tracking/alpha_beta.hpp"

#include <cmath>
#include <stdexcept>

namespace radreg {

void alpha_beta_from_tracking_index(double lambda, double& alpha, double& beta) {
  if (!(lambda > 0.0)) throw std::invalid_argument("alpha_beta_from_tracking_index: lambda > 0");
  const double l2 = lambda * lambda;
  const double r = std::sqrt(l2 + 8.0 * lambda);
  alpha = (-(l2 + 8.0 * lambda) + (lambda + 4.0) * r) / 8.0;
  beta = (l2 + 4.0 * lambda - lambda * r) / 4.0;
}

AlphaBetaGains alpha_beta_gains(double sigma_accel_horizontal, double sigma_accel_vertical,
                                double period_s, const Vec3& sigma_measurement_m) {
  AlphaBetaGains g;
  const double sa[3] = {sigma_accel_horizontal, sigma_accel_horizontal, sigma_accel_vertical};
  for (int i = 0; i < 3; ++i) {
    const double lambda = sa[i] * period_s * period_s / sigma_measurement_m(i);
    alpha_beta_from_tracking_index(lambda, g.alpha(i), g.beta(i));
  }
  return g;
}

AlphaBetaFilter::AlphaBetaFilter(const AlphaBetaGains& gains) : gains_(gains) {
  for (int i = 0; i < 3; ++i)
    if (!(gains_.alpha(i) > 0.0 && gains_.alpha(i) <= 1.0 && gains_.beta(i) > 0.0 &&
          gains_.beta(i) < 2.0))
      throw std::invalid_argument("AlphaBetaFilter: gains out of range");
}

void AlphaBetaFilter::init(Time t, const Polar& z) {
  x_ = polar_to_enu(z);
  v_.setZero();
  t_ = t;
  plots_ = 1;
}

double AlphaBetaFilter::update(Time t, const Polar& z) {
  if (plots_ == 0 || t < t_) return kRejected;
  const Vec3 m = polar_to_enu(z);
  const double dt = t - t_;
  if (dt == 0.0) {
    const Vec3 r = m - x_;
    x_ += gains_.alpha.cwiseProduct(r);
    return r.norm();
  }
  const Vec3 xp = x_ + dt * v_;
  const Vec3 r = m - xp;
  const double n = plots_ + 1.0;  // this plot's rank
  const double a_n = 2.0 * (2.0 * n - 1.0) / (n * (n + 1.0)), b_n = 6.0 / (n * (n + 1.0));
  const Vec3 a = gains_.alpha.cwiseMax(a_n), b = gains_.beta.cwiseMax(b_n);
  x_ = xp + a.cwiseProduct(r);
  v_ += b.cwiseProduct(r) / dt;
  t_ = t;
  ++plots_;
  return r.norm();
}

State6 AlphaBetaFilter::state() const {
  State6 s;
  s << x_, v_;
  return s;
}

}  // namespace radreg
