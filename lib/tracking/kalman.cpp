#include "tracking/kalman.hpp"

#include <Eigen/Cholesky>

#include <cmath>
#include <numbers>

namespace radreg {

Cov6 cv_transition(double dt) {
  Cov6 f = Cov6::Identity();
  f.topRightCorner<3, 3>().diagonal().setConstant(dt);
  return f;
}

Cov6 cv_process_noise(double dt, double q_horizontal, double q_vertical) {
  Cov6 q = Cov6::Zero();
  const double dt2 = dt * dt, dt3 = dt2 * dt;
  const double qa[3] = {q_horizontal, q_horizontal, q_vertical};
  for (int i = 0; i < 3; ++i) {
    q(i, i) = qa[i] * dt3 / 3.0;
    q(i, i + 3) = q(i + 3, i) = qa[i] * dt2 / 2.0;
    q(i + 3, i + 3) = qa[i] * dt;
  }
  return q;
}

void cv_initial(const ConvertedMeasurement& m, double speed_sigma_mps,
                double vertical_speed_sigma_mps, State6& x, Cov6& P) {
  x.setZero();
  x.head<3>() = m.z;
  P.setZero();
  P.topLeftCorner<3, 3>() = m.R;
  P(3, 3) = P(4, 4) = speed_sigma_mps * speed_sigma_mps;
  P(5, 5) = vertical_speed_sigma_mps * vertical_speed_sigma_mps;
}

double position_update(State6& x, Cov6& P, const ConvertedMeasurement& m, double* log_lik) {
  const Vec3 nu = m.z - x.head<3>();
  const Mat3 s = P.topLeftCorner<3, 3>() + m.R;
  const Eigen::LLT<Mat3> llt(s);
  // K = P Hᵀ S⁻¹ ; P Hᵀ = P.leftCols<3>()
  const Eigen::Matrix<double, 6, 3> pht = P.leftCols<3>();
  const Eigen::Matrix<double, 6, 3> k = llt.solve(pht.transpose()).transpose();
  const Vec3 w = llt.solve(nu);
  const double nis = nu.dot(w);
  x.noalias() += k * nu;
  // Joseph form: P = (I − K H) P (I − K H)ᵀ + K R Kᵀ
  Cov6 a = Cov6::Identity();
  a.leftCols<3>() -= k;
  Cov6 p_new;
  p_new.noalias() = a * P * a.transpose();
  p_new.noalias() += k * m.R * k.transpose();
  P = 0.5 * (p_new + p_new.transpose());
  if (log_lik != nullptr) {
    const Mat3 l = llt.matrixL();
    const double log_det = 2.0 * (std::log(l(0, 0)) + std::log(l(1, 1)) + std::log(l(2, 2)));
    *log_lik = -0.5 * (nis + log_det + 3.0 * std::log(2.0 * std::numbers::pi));
  }
  return nis;
}

double position_nis(const State6& x, const Cov6& P, const ConvertedMeasurement& m) {
  const Vec3 nu = m.z - x.head<3>();
  const Mat3 s = P.topLeftCorner<3, 3>() + m.R;
  return nu.dot(Eigen::LLT<Mat3>(s).solve(nu));
}

CvFilter::CvFilter(CvConfig cfg) : cfg_(cfg) {}

void CvFilter::init(Time t, const Polar& z, const MeasurementNoise& noise) {
  cv_initial(convert_measurement(z, noise), cfg_.init_speed_sigma_mps,
             cfg_.init_vertical_speed_sigma_mps, x_, P_);
  t_ = t;
  initialized_ = true;
  reject_next_ = false;
}

void CvFilter::predict(Time t) {
  if (!initialized_) return;
  if (t < t_) {
    reject_next_ = true;
    return;
  }
  reject_next_ = false;
  const double dt = t - t_;
  if (dt == 0.0) return;
  // F x and F P Fᵀ + Q exploiting the block structure of F.
  x_.head<3>() += dt * x_.tail<3>();
  Cov6 p = P_;
  // rows: p_top = P_top + dt P_bottom
  p.topRows<3>() += dt * P_.bottomRows<3>();
  Cov6 p2 = p;
  // cols: p2_left = p_left + dt p_right
  p2.leftCols<3>() += dt * p.rightCols<3>();
  P_ = p2 + cv_process_noise(dt, cfg_.q_horizontal, cfg_.q_vertical);
  t_ = t;
}

double CvFilter::update(const Polar& z, const MeasurementNoise& noise) {
  if (!initialized_ || reject_next_) {
    reject_next_ = false;
    return kRejected;
  }
  return position_update(x_, P_, convert_measurement(z, noise));
}

double CvFilter::update(Time t, const Polar& z, const MeasurementNoise& noise) {
  if (!initialized_ || t < t_) return kRejected;
  predict(t);
  return update(z, noise);
}

void CvFilter::add_process_noise(double dt, double q_horizontal, double q_vertical) {
  if (!initialized_ || !(dt > 0.0)) return;
  P_ += cv_process_noise(dt, q_horizontal, q_vertical);
}

double CvFilter::nis_with_extra_noise(Time t, const Polar& z, const MeasurementNoise& noise, double q_horizontal,
                                      double q_vertical) const {
  if (!initialized_ || t < t_) return kRejected;
  CvFilter copy = *this;
  const double dt = t - t_;
  copy.predict(t);
  copy.add_process_noise(dt, q_horizontal, q_vertical);
  return position_nis(copy.x_, copy.P_, convert_measurement(z, noise));
}

double CvFilter::nis(Time t, const Polar& z, const MeasurementNoise& noise) const {
  if (!initialized_ || t < t_) return kRejected;
  CvFilter copy = *this;
  copy.predict(t);
  return position_nis(copy.x_, copy.P_, convert_measurement(z, noise));
}

}  // namespace radreg
