#include "tracking/imm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace radreg {

ModeMatrix uniform_transition(int n, double p_stay) {
  ModeMatrix pi(n, n);
  const double off = n > 1 ? (1.0 - p_stay) / (n - 1) : 0.0;
  pi.setConstant(off);
  pi.diagonal().setConstant(n > 1 ? p_stay : 1.0);
  return pi;
}

std::vector<MotionModel> default_imm_models() {
  // CV with little noise; turns with more (their rate is only approximately the target's).
  return {MotionModel{0.0, 0.5, 0.1}, MotionModel{1.5, 2.0, 0.1}, MotionModel{-1.5, 2.0, 0.1},
          MotionModel{3.0, 2.0, 0.1}, MotionModel{-3.0, 2.0, 0.1}};
}

// ---------------------------------------------------------------------------------------------
// ImmBank

void ImmBank::init_all(const State6& x, const Cov6& P) {
  for (int i = 0; i < n_; ++i) {
    modes_[i].x = x;
    modes_[i].P = P;
    modes_[i].log_likelihood = 0.0;
    modes_[i].nis = 0.0;
  }
}

void ImmBank::mix_and_predict(const ModeMatrix& pi, double dt) {
  const int n = n_;
  std::array<double, kMaxImmModels> c{};
  for (int j = 0; j < n; ++j) {
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += pi(i, j) * modes_[i].probability;
    c[j] = s;
  }
  std::array<State6, kMaxImmModels> x0;
  std::array<Cov6, kMaxImmModels> p0;
  for (int j = 0; j < n; ++j) {
    State6 xm = State6::Zero();
    std::array<double, kMaxImmModels> w{};
    if (c[j] > 0.0) {
      for (int i = 0; i < n; ++i) w[i] = pi(i, j) * modes_[i].probability / c[j];
    } else {
      w[j] = 1.0;  // a mode with no predicted mass keeps its own estimate
    }
    for (int i = 0; i < n; ++i)
      if (w[i] != 0.0) xm.noalias() += w[i] * modes_[i].x;
    Cov6 pm = Cov6::Zero();
    for (int i = 0; i < n; ++i) {
      if (w[i] == 0.0) continue;
      const State6 d = modes_[i].x - xm;
      pm.noalias() += w[i] * (modes_[i].P + d * d.transpose());
    }
    x0[j] = xm;
    p0[j] = pm;
  }
  for (int j = 0; j < n; ++j) {
    modes_[j].x = x0[j];
    modes_[j].P = p0[j];
    modes_[j].probability = c[j];
    predict_state(modes_[j].model, dt, modes_[j].x, modes_[j].P);
  }
}

double ImmBank::update(const ConvertedMeasurement& m) {
  const int n = n_;
  // NIS against the combined prediction.
  State6 xc;
  Cov6 pc;
  combine(xc, pc);
  const double nis = position_nis(xc, pc, m);
  double max_log = -std::numeric_limits<double>::infinity();
  std::array<double, kMaxImmModels> lw{};
  for (int j = 0; j < n; ++j) {
    ImmMode& md = modes_[j];
    double ll = 0.0;
    md.nis = position_update(md.x, md.P, m, &ll);
    md.log_likelihood = ll;
    lw[j] = md.probability > 0.0 ? ll + std::log(md.probability)
                                 : -std::numeric_limits<double>::infinity();
    max_log = std::max(max_log, lw[j]);
  }
  if (!std::isfinite(max_log)) {
    // Degenerate (every weight zero): fall back to uniform.
    for (int j = 0; j < n; ++j) modes_[j].probability = 1.0 / n;
    return nis;
  }
  double sum = 0.0;
  for (int j = 0; j < n; ++j) {
    lw[j] = std::exp(lw[j] - max_log);
    sum += lw[j];
  }
  for (int j = 0; j < n; ++j) modes_[j].probability = lw[j] / sum;
  return nis;
}

void ImmBank::combine(State6& x, Cov6& P) const {
  x.setZero();
  double total = 0.0;
  for (int j = 0; j < n_; ++j) total += modes_[j].probability;
  const double inv = total > 0.0 ? 1.0 / total : 0.0;
  for (int j = 0; j < n_; ++j) x.noalias() += (modes_[j].probability * inv) * modes_[j].x;
  P.setZero();
  for (int j = 0; j < n_; ++j) {
    const State6 d = modes_[j].x - x;
    P.noalias() += (modes_[j].probability * inv) * (modes_[j].P + d * d.transpose());
  }
}

// ---------------------------------------------------------------------------------------------
// ImmFilter

ImmFilter::ImmFilter(const ImmConfig& cfg) : ImmCore(cfg.init_speed_sigma_mps, cfg.init_vertical_speed_sigma_mps) {
  const int n = static_cast<int>(cfg.models.size());
  if (n < 1 || n > kMaxImmModels) throw std::invalid_argument("ImmFilter: 1..kMaxImmModels models");
  if (cfg.transition.size() != 0) {
    if (cfg.transition.rows() != n || cfg.transition.cols() != n)
      throw std::invalid_argument("ImmFilter: transition matrix must be n x n");
    for (int i = 0; i < n; ++i)
      if (std::abs(cfg.transition.row(i).sum() - 1.0) > 1e-9 || cfg.transition.row(i).minCoeff() < 0)
        throw std::invalid_argument("ImmFilter: transition rows must be probabilities");
    pi_ = cfg.transition;
  } else {
    if (!(cfg.p_stay > 0.0 && cfg.p_stay <= 1.0))
      throw std::invalid_argument("ImmFilter: p_stay in (0, 1]");
    pi_ = uniform_transition(n, cfg.p_stay);
  }
  prior_.setConstant(n, 1.0 / n);
  if (!cfg.initial_probabilities.empty()) {
    if (static_cast<int>(cfg.initial_probabilities.size()) != n)
      throw std::invalid_argument("ImmFilter: initial_probabilities must have n entries");
    double s = 0.0;
    for (int i = 0; i < n; ++i) {
      if (cfg.initial_probabilities[i] < 0.0) throw std::invalid_argument("ImmFilter: prior < 0");
      prior_(i) = cfg.initial_probabilities[i];
      s += prior_(i);
    }
    if (std::abs(s - 1.0) > 1e-9) throw std::invalid_argument("ImmFilter: prior must sum to 1");
  }
  bank_.resize(n);
  for (int i = 0; i < n; ++i) {
    bank_.mode(i).model = cfg.models[i];
    bank_.mode(i).probability = prior_(i);
  }
}

void ImmCore::start(Time t, const Polar& z, const MeasurementNoise& noise) { start(t, convert_measurement(z, noise)); }

void ImmCore::start(Time t, const ConvertedMeasurement& m) {
  cv_initial(m, init_speed_sigma_, init_vspeed_sigma_, x_, P_);
  bank_.init_all(x_, P_);
  t_ = t;
  initialized_ = true;
  reject_next_ = false;
}

void ImmCore::advance(Time t, const ModeMatrix& pi) {
  if (!initialized_) return;
  if (t < t_) {
    reject_next_ = true;
    return;
  }
  reject_next_ = false;
  if (t == t_) return;
  bank_.mix_and_predict(pi, t - t_);
  bank_.combine(x_, P_);
  t_ = t;
}

double ImmCore::correct(const Polar& z, const MeasurementNoise& noise) {
  if (!initialized_ || reject_next_) {
    reject_next_ = false;
    return kRejected;
  }
  return correct(convert_measurement(z, noise));
}

double ImmCore::correct(const ConvertedMeasurement& m) {
  if (!initialized_ || reject_next_) {
    reject_next_ = false;
    return kRejected;
  }
  const double nis = bank_.update(m);
  bank_.combine(x_, P_);
  return nis;
}

void ImmFilter::init(Time t, const Polar& z, const MeasurementNoise& noise) {
  start(t, z, noise);
  for (int i = 0; i < bank_.size(); ++i) bank_.mode(i).probability = prior_(i);
}

double ImmFilter::update(Time t, const Polar& z, const MeasurementNoise& noise) {
  if (!initialized() || t < time()) return kRejected;
  predict(t);
  return update(z, noise);
}

void ImmFilter::init(Time t, const ConvertedMeasurement& m) {
  start(t, m);
  for (int i = 0; i < bank_.size(); ++i) bank_.mode(i).probability = prior_(i);
}

double ImmFilter::update(Time t, const ConvertedMeasurement& m) {
  if (!initialized() || t < time()) return kRejected;
  predict(t);
  return correct(m);
}

ModeVector ImmFilter::mode_probabilities() const {
  ModeVector p(bank_.size());
  for (int i = 0; i < bank_.size(); ++i) p(i) = bank_.mode(i).probability;
  return p;
}

double ImmFilter::expected_turn_rate_dps() const {
  double w = 0.0;
  for (int i = 0; i < bank_.size(); ++i)
    w += bank_.mode(i).probability * bank_.mode(i).model.turn_rate_dps;
  return w;
}

}  // namespace radreg
