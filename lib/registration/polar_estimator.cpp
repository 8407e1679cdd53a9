#include "registration/polar_estimator.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "geo/frames.hpp"
#include "registration/robust.hpp"

namespace radreg {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
using Row3x5 = Eigen::Matrix<double, 3, kPolarParams>;
using Free = std::array<bool, kPolarParams>;

struct PairData {
  Vec3 a, v;
  double r, az, el;  // measured, radians
};

double wrap_pi(double x) {
  x = std::fmod(x + kPi, 2.0 * kPi);
  if (x < 0.0) x += 2.0 * kPi;
  return x - kPi;
}

// Internal parameter vector: (r₀ m, g, α₀ rad, ε₀ rad, Δt s).
PolarVector to_internal(const PolarBias& b) {
  PolarVector t;
  t << b.range_offset_m, b.range_gain, b.azimuth_offset_deg * kDeg, b.elevation_offset_deg * kDeg,
      b.time_offset_s;
  return t;
}
PolarBias to_bias(const PolarVector& t) {
  PolarBias b;
  b.range_offset_m = t[0];
  b.range_gain = t[1];
  b.azimuth_offset_deg = t[2] / kDeg;
  b.elevation_offset_deg = t[3] / kDeg;
  b.time_offset_s = t[4];
  return b;
}

// Residual e = measured − predicted and, optionally, J = ∂predicted/∂θ (internal units).
void model(const PairData& d, const PolarVector& th, Vec3& e, Row3x5* jac) {
  const Vec3 p = d.a - th[4] * d.v;
  const double h2 = p.x() * p.x() + p.y() * p.y();
  const double h = std::sqrt(h2);
  const double r2 = h2 + p.z() * p.z();
  const double r = std::sqrt(r2);
  const double az = std::atan2(p.x(), p.y());
  const double el = std::atan2(p.z(), h);
  e[0] = d.r - (th[1] * r + th[0]);
  e[1] = wrap_pi(d.az - (az + th[2]));
  e[2] = d.el - (el + th[3]);
  if (jac) {
    const Vec3 gr = p / r;
    const Vec3 gaz(p.y() / h2, -p.x() / h2, 0.0);
    const Vec3 gel(-p.z() * p.x() / (r2 * h), -p.z() * p.y() / (r2 * h), h / r2);
    Row3x5& j = *jac;
    j << 1.0, r, 0.0, 0.0, -th[1] * gr.dot(d.v),
         0.0, 0.0, 1.0, 0.0, -gaz.dot(d.v),
         0.0, 0.0, 0.0, 1.0, -gel.dot(d.v);
  }
}

std::vector<int> free_indices(const Free& f) {
  std::vector<int> idx;
  for (int j = 0; j < kPolarParams; ++j)
    if (f[j]) idx.push_back(j);
  return idx;
}

Eigen::MatrixXd sub(const PolarMatrix& m, const std::vector<int>& idx) {
  const auto k = static_cast<Eigen::Index>(idx.size());
  Eigen::MatrixXd s(k, k);
  for (Eigen::Index a = 0; a < k; ++a)
    for (Eigen::Index b = 0; b < k; ++b) s(a, b) = m(idx[a], idx[b]);
  return s;
}

// Holds parameters along unobservable directions of the normalised information `fn`.
void hold_unobservable(const PolarMatrix& fn, Free& free, double ratio) {
  for (;;) {
    const std::vector<int> idx = free_indices(free);
    if (idx.empty()) return;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(sub(fn, idx));
    const double lmin = es.eigenvalues()[0];
    if (lmin * ratio * ratio >= 1.0) return;  // data σ along it = 1/√λ ≤ ratio
    Eigen::Index j = 0;
    es.eigenvectors().col(0).cwiseAbs().maxCoeff(&j);
    free[idx[static_cast<std::size_t>(j)]] = false;
  }
}

}  // namespace

Polar predict_polar(const MatchedPair& pair, const PolarBias& b) {
  const Vec3 p = pair.adsb_enu_m - b.time_offset_s * pair.adsb_vel_enu_mps;
  const Polar t = enu_to_polar(p);
  return {b.range_gain * t.range_m + b.range_offset_m, wrap_360(t.azimuth_deg + b.azimuth_offset_deg),
          t.elevation_deg + b.elevation_offset_deg};
}

PolarFit estimate_polar_bias(std::span<const MatchedPair> pairs, const Prior& prior,
                             const PolarEstimatorConfig& cfg) {
  PolarFit fit;
  const std::size_t n_all = pairs.size();
  const std::size_t n = (cfg.max_pairs == 0 || cfg.max_pairs >= n_all) ? n_all : cfg.max_pairs;
  fit.pairs_used = n;
  const PolarVector prior_mean = to_internal(prior.polar_mean);
  PolarVector scale;
  scale << prior.polar_scale.range_offset_m, prior.polar_scale.range_gain,
      prior.polar_scale.azimuth_offset_deg * kDeg, prior.polar_scale.elevation_offset_deg * kDeg,
      prior.polar_scale.time_offset_s;
  fit.bias = prior.polar_mean;
  for (int j = 0; j < kPolarParams; ++j) {
    fit.held[j] = true;
    fit.covariance(j, j) = fit.crlb(j, j) = 0.0;
  }
  if (n < 10) return fit;

  std::vector<PairData> data(n);
  for (std::size_t k = 0; k < n; ++k) {
    const MatchedPair& p = pairs[k * n_all / n];
    data[k] = {p.adsb_enu_m, p.adsb_vel_enu_mps, p.radar.range_m, p.radar.azimuth_deg * kDeg,
               p.radar.elevation_deg * kDeg};
  }

  PolarVector th = cfg.initial ? to_internal(*cfg.initial) : prior_mean;
  Vec3 sigma(prior.range_sigma_m, prior.azimuth_sigma_deg * kDeg, prior.elevation_sigma_deg * kDeg);
  Free free = cfg.estimate;
  for (int j = 0; j < kPolarParams; ++j)
    if (!free[j]) th[j] = prior_mean[j];

  std::vector<Vec3> res(n);
  std::vector<double> comp, scratch;
  // Residuals at th; σ from 1.4826·MAD (on ≤ max_sub residuals when `fast`).
  auto update_residuals = [&](bool fast) {
    for (std::size_t i = 0; i < n; ++i) model(data[i], th, res[i], nullptr);
    const std::size_t max_sub = 4096;
    const std::size_t m = (!fast || n <= max_sub) ? n : max_sub;
    comp.resize(m);
    for (int k = 0; k < 3; ++k) {
      for (std::size_t s = 0; s < m; ++s) comp[s] = res[s * n / m][k];
      sigma[k] = std::max(mad_sigma(comp, scratch), 1e-12);
    }
  };
  // Normalised information Σ Jₙᵀ diag(1/σ²) Jₙ at th (all five parameters).
  auto information = [&]() {
    PolarMatrix f = PolarMatrix::Zero();
    const Vec3 w = sigma.cwiseAbs2().cwiseInverse();
    Row3x5 j;
    Vec3 e;
    for (std::size_t i = 0; i < n; ++i) {
      model(data[i], th, e, &j);
      const Row3x5 jn = j * scale.asDiagonal();
      f.noalias() += jn.transpose() * w.asDiagonal() * jn;
    }
    return f;
  };

  hold_unobservable(information(), free, cfg.unobservable_ratio);
  for (int j = 0; j < kPolarParams; ++j)
    if (!free[j]) th[j] = prior_mean[j];

  int total_it = 0;
  for (int outer = 0; outer < 4; ++outer) {
    const std::vector<int> idx = free_indices(free);
    fit.converged = idx.empty();
    for (int it = 0; it < cfg.max_iterations && !idx.empty(); ++it) {
      update_residuals(true);
      ++total_it;
      const bool robust = (it > 0 || outer > 0 || cfg.initial.has_value());
      PolarMatrix h = PolarMatrix::Zero();
      PolarVector g = PolarVector::Zero();
      const Vec3 inv_s2 = sigma.cwiseAbs2().cwiseInverse();
      Row3x5 j;
      Vec3 e;
      for (std::size_t i = 0; i < n; ++i) {
        model(data[i], th, e, &j);
        Vec3 w = inv_s2;
        if (robust)
          for (int k = 0; k < 3; ++k) w[k] *= huber_weight(e[k] / sigma[k], cfg.huber_k);
        const Row3x5 jn = j * scale.asDiagonal();
        const Row3x5 wj = w.asDiagonal() * jn;
        h.noalias() += jn.transpose() * wj;
        g.noalias() += wj.transpose() * e;
      }
      const Eigen::MatrixXd hs = sub(h, idx);
      Eigen::VectorXd gs(static_cast<Eigen::Index>(idx.size()));
      for (std::size_t a = 0; a < idx.size(); ++a) gs[static_cast<Eigen::Index>(a)] = g[idx[a]];
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(hs);
      if (ldlt.info() != Eigen::Success) return fit;
      const Eigen::VectorXd step = ldlt.solve(gs);
      if (!step.allFinite()) return fit;
      for (std::size_t a = 0; a < idx.size(); ++a)
        th[idx[a]] += scale[idx[a]] * step[static_cast<Eigen::Index>(a)];
      if (robust && step.cwiseAbs().maxCoeff() < cfg.tolerance) {
        fit.converged = true;
        break;
      }
    }
    update_residuals(false);
    // Re-check observability with the estimated noise; refit if something else must be held.
    Free again = free;
    hold_unobservable(information(), again, cfg.unobservable_ratio);
    if (again == free) break;
    free = again;
    for (int k = 0; k < kPolarParams; ++k)
      if (!free[k]) th[k] = prior_mean[k];
  }
  fit.iterations = total_it;

  // Relative bound of each parameter with all five free (pseudo-inverse of the information).
  const PolarMatrix fn = information();
  {
    const Eigen::SelfAdjointEigenSolver<PolarMatrix> es(fn);
    const PolarVector inv_l = es.eigenvalues().cwiseMax(1e-12).cwiseInverse();
    const PolarMatrix pinv = es.eigenvectors() * inv_l.asDiagonal() * es.eigenvectors().transpose();
    fit.relative_bound = pinv.diagonal().cwiseSqrt().cwiseMin(1e6);
  }

  // Sandwich covariance and CRLB of the free parameters, normalised coordinates.
  const std::vector<int> idx = free_indices(free);
  PolarMatrix a = PolarMatrix::Zero(), b = PolarMatrix::Zero();
  std::size_t outside = 0;
  {
    Row3x5 j;
    Vec3 e;
    const Vec3 inv_s2 = sigma.cwiseAbs2().cwiseInverse();
    for (std::size_t i = 0; i < n; ++i) {
      model(data[i], th, e, &j);
      const Row3x5 jn = j * scale.asDiagonal();
      Vec3 dpsi, psi2;
      for (int k = 0; k < 3; ++k) {
        const double u = e[k] / sigma[k];
        const bool inside = std::abs(u) <= cfg.huber_k;
        outside += inside ? 0 : 1;
        dpsi[k] = inside ? inv_s2[k] : 0.0;
        const double psi = inside ? u : std::copysign(cfg.huber_k, u);
        psi2[k] = psi * psi * inv_s2[k];
      }
      a.noalias() += jn.transpose() * dpsi.asDiagonal() * jn;
      b.noalias() += jn.transpose() * psi2.asDiagonal() * jn;
    }
  }
  fit.downweighted_share = static_cast<double>(outside) / (3.0 * static_cast<double>(n));

  // Output units: (m, 1, deg, deg, s) = internal × u.
  PolarVector unit;
  unit << 1.0, 1.0, 1.0 / kDeg, 1.0 / kDeg, 1.0;
  const PolarVector out_scale = scale.cwiseProduct(unit);
  fit.covariance.setZero();
  fit.crlb.setZero();
  if (!idx.empty()) {
    const Eigen::MatrixXd fs = sub(fn, idx), as = sub(a, idx), bs = sub(b, idx);
    const auto k = static_cast<Eigen::Index>(idx.size());
    const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(k, k);
    const Eigen::MatrixXd crlb = fs.ldlt().solve(eye);
    const Eigen::MatrixXd ainv = as.ldlt().solve(eye);
    const Eigen::MatrixXd cov = floor_to_bound(ainv * bs * ainv.transpose(), crlb);
    if (!crlb.allFinite() || !cov.allFinite()) return fit;
    for (Eigen::Index r = 0; r < k; ++r)
      for (Eigen::Index c = 0; c < k; ++c) {
        const double s = out_scale[idx[r]] * out_scale[idx[c]];
        fit.crlb(idx[r], idx[c]) = crlb(r, c) * s;
        fit.covariance(idx[r], idx[c]) = cov(r, c) * s;
      }
  }
  for (int j = 0; j < kPolarParams; ++j) {
    fit.held[j] = !free[j];
    if (!free[j]) {
      th[j] = prior_mean[j];
      fit.covariance(j, j) = fit.crlb(j, j) = out_scale[j] * out_scale[j];
    }
  }
  fit.bias = to_bias(th);
  fit.range_sigma_m = sigma[0];
  fit.azimuth_sigma_deg = sigma[1] / kDeg;
  fit.elevation_sigma_deg = sigma[2] / kDeg;
  fit.valid = true;
  return fit;
}

}  // namespace radreg
