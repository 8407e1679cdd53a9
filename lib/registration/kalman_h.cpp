#include "registration/kalman_h.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

#include "geo/frames.hpp"
#include "registration/rigid_fit.hpp"

namespace radreg {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kL = 1e5;  // rotation scaling, m
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = RigidMatrix;
using Mat36 = Eigen::Matrix<double, 3, 6>;

}  // namespace

KalmanHRegistration::KalmanHRegistration(const Prior& prior, const KalmanHConfig& cfg)
    : prior_(prior), cfg_(cfg) {
  const double sr = prior.rotation_scale_deg * kDeg * kL, st = prior.translation_scale_m;
  p_.setZero();
  p_.diagonal() << sr * sr, sr * sr, sr * sr, st * st, st * st, st * st;
}

Mat6 KalmanHRegistration::covariance() const {
  Mat6 s = Mat6::Identity();
  s.diagonal().head<3>().setConstant(1.0 / kL);
  return s * p_ * s;
}

void KalmanHRegistration::update(Time time, std::span<const MatchedPair> slice) {
  if (started_ && time > last_) {
    const double dt = time - last_;
    const double qr = cfg_.rotation_noise_rad_per_sqrt_s * kL, qt = cfg_.translation_noise_m_per_sqrt_s;
    p_.diagonal().head<3>().array() += qr * qr * dt;
    p_.diagonal().tail<3>().array() += qt * qt * dt;
  }
  started_ = true;
  last_ = std::max(last_, time);
  ++slices_;

  const Mat6 p_prior = p_;
  Mat6 info = p_prior.ldlt().solve(Mat6::Identity());
  Vec6 y = Vec6::Zero();
  const double sc2 = prior_.cartesian_sigma_m * prior_.cartesian_sigma_m;
  const Vec3 polar_var(prior_.range_sigma_m * prior_.range_sigma_m,
                       std::pow(prior_.azimuth_sigma_deg * kDeg, 2),
                       std::pow(prior_.elevation_sigma_deg * kDeg, 2));
  bool any = false;
  for (const MatchedPair& pr : slice) {
    const Vec3 m = polar_to_enu(pr.radar);
    const Vec3 q = rot_ * pr.adsb_enu_m;
    const Vec3 z = m - q - tr_;
    Mat36 h;
    h.leftCols<3>() = -so3::hat(q) / kL;
    h.rightCols<3>() = Mat3::Identity();
    const Mat3 j = polar_to_enu_jacobian(pr.radar);
    Mat3 r = j * polar_var.asDiagonal() * j.transpose();
    r.diagonal().array() += sc2 + 1e-6;
    const Mat3 s = h * p_prior * h.transpose() + r;
    const double nis = z.dot(s.ldlt().solve(z));
    if (!(nis <= cfg_.gate_chi2)) {
      ++rejected_;
      continue;
    }
    const Mat3 ri = r.inverse();
    info.noalias() += h.transpose() * ri * h;
    y.noalias() += h.transpose() * ri * z;
    ++used_;
    any = true;
  }
  if (!any) return;
  p_ = info.ldlt().solve(Mat6::Identity());
  p_ = 0.5 * (p_ + p_.transpose());
  const Vec6 dx = p_ * y;
  rot_ = so3::exp(dx.head<3>() / kL) * rot_;
  tr_ += dx.tail<3>();
}

KalmanHResult kalman_h_register(std::span<const MatchedPair> pairs, const Prior& prior,
                                const KalmanHConfig& cfg) {
  KalmanHResult out;
  if (pairs.empty()) return out;
  std::vector<std::size_t> order(pairs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return pairs[a].time < pairs[b].time; });
  KalmanHRegistration kf(prior, cfg);
  const double t0 = pairs[order.front()].time;
  const double slice = cfg.slice_s > 0.0 ? cfg.slice_s : 4.0;
  std::vector<MatchedPair> batch;
  long current = std::lround(std::floor((pairs[order.front()].time - t0) / slice));
  for (std::size_t k = 0; k <= order.size(); ++k) {
    const long s = k < order.size() ? std::lround(std::floor((pairs[order[k]].time - t0) / slice)) : current + 1;
    if (s != current) {
      kf.update(t0 + static_cast<double>(current + 1) * slice, batch);
      batch.clear();
      current = s;
    }
    if (k < order.size()) batch.push_back(pairs[order[k]]);
  }
  out.bias = kf.bias();
  out.covariance = kf.covariance();
  out.slices = kf.slices();
  out.pairs_used = kf.pairs_used();
  out.pairs_rejected = kf.pairs_rejected();
  return out;
}

}  // namespace radreg
