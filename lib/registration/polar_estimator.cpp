#include "registration/polar_estimator.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "geo/frames.hpp"
#include "errormodel/robust.hpp"
#include "registration/covariance_bound.hpp"

namespace radreg {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr std::size_t kCoarsePairs = 4096;  // coarse-stage subsample
constexpr std::size_t kScalePairs = 1024;   // MAD scale during the iterations
constexpr std::size_t kFinalScalePairs = 8192;  // MAD scale of the final estimate
using Free = std::array<bool, kPolarParams>;

// One pair: ADS-B position/velocity, the measurement (radians), and the model linearised in Δt
// about a reference Δt_ref: the truth p_ref = a − Δt_ref·v, its range, the measured-minus-
// reference angle differences and the derivatives of (range, azimuth, elevation) with respect
// to Δt there. Everything but Δt enters the model linearly, so with this reference each
// iteration is a few flops per pair; the reference is recomputed (exactly, atan2 etc.) whenever
// Δt has moved from it by enough that the neglected second-order term could matter
// (|Δt − Δt_ref|·|v|/r > 1e-4: below 1e-8 rad and 1 mm).
struct PairData {
  double mr;            // measured range (m)
  double r, eaz, eel;   // reference range; wrap(measured az − az_ref), measured el − el_ref (rad)
  double dr, daz, del;  // d(range, az, el)/dΔt at the reference
};

double wrap_pi(double x) {
  x = std::fmod(x + kPi, 2.0 * kPi);
  if (x < 0.0) x += 2.0 * kPi;
  return x - kPi;
}

void relinearise(const MatchedPair& m, PairData& d, double dt) {
  const Vec3& v = m.adsb_vel_enu_mps;
  const Vec3 p = m.adsb_enu_m - dt * v;
  // (A target right above the antenna has no azimuth; 1 m² keeps the derivatives finite.)
  const double h2 = std::max(p.x() * p.x() + p.y() * p.y(), 1.0);
  const double h = std::sqrt(h2);
  const double r2 = h2 + p.z() * p.z();
  const double r = std::sqrt(r2);
  d.mr = m.radar.range_m;
  d.r = r;
  d.eaz = wrap_pi(m.radar.azimuth_deg * kDeg - std::atan2(p.x(), p.y()));
  d.eel = m.radar.elevation_deg * kDeg - std::atan2(p.z(), h);
  d.dr = -p.dot(v) / r;
  d.daz = -(p.y() * v.x() - p.x() * v.y()) / h2;
  d.del = -((-p.z() * p.x() / (r2 * h)) * v.x() + (-p.z() * p.y() / (r2 * h)) * v.y() +
            (h / r2) * v.z());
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

// Residual e = measured − predicted and the non-constant Jacobian entries of the predicted
// measurement: J = [[1, j01, 0, 0, j04], [0, 0, 1, 0, j14], [0, 0, 0, 1, j24]].
struct Lin {
  Vec3 e;
  double j01, j04, j14, j24;
};
inline Lin evaluate(const PairData& d, const PolarVector& th, double dt_ref) {
  const double x = th[4] - dt_ref;
  const double rr = d.r + x * d.dr;
  Lin l;
  l.e = Vec3(d.mr - (th[1] * rr + th[0]), d.eaz - (x * d.daz + th[2]), d.eel - (x * d.del + th[3]));
  l.j01 = rr;
  l.j04 = th[1] * d.dr;
  l.j14 = d.daz;
  l.j24 = d.del;
  return l;
}

// Adds Jᵀ diag(w) J and Jᵀ diag(w) e (physical internal units) for one pair.
inline void add(const Lin& l, const Vec3& w, PolarMatrix& h, PolarVector* g) {
  const double w0 = w[0], w1 = w[1], w2 = w[2];
  h(0, 0) += w0;
  h(0, 1) += w0 * l.j01;
  h(0, 4) += w0 * l.j04;
  h(1, 1) += w0 * l.j01 * l.j01;
  h(1, 4) += w0 * l.j01 * l.j04;
  h(2, 2) += w1;
  h(2, 4) += w1 * l.j14;
  h(3, 3) += w2;
  h(3, 4) += w2 * l.j24;
  h(4, 4) += w0 * l.j04 * l.j04 + w1 * l.j14 * l.j14 + w2 * l.j24 * l.j24;
  if (g) {
    const double a = w0 * l.e[0], b = w1 * l.e[1], c = w2 * l.e[2];
    (*g)[0] += a;
    (*g)[1] += a * l.j01;
    (*g)[2] += b;
    (*g)[3] += c;
    (*g)[4] += a * l.j04 + b * l.j14 + c * l.j24;
  }
}

// Upper triangle → full, then normalise: Hₙ = S H S.
PolarMatrix finish(PolarMatrix h, const PolarVector& scale) {
  for (int r = 0; r < kPolarParams; ++r)
    for (int c = 0; c < r; ++c) h(r, c) = h(c, r);
  return scale.asDiagonal() * h * scale.asDiagonal();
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
    for (Eigen::Index b = 0; b < k; ++b) s(a, b) = m(idx[static_cast<std::size_t>(a)], idx[static_cast<std::size_t>(b)]);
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
    free[static_cast<std::size_t>(idx[static_cast<std::size_t>(j)])] = false;
  }
}

}  // namespace

Polar predict_polar(const MatchedPair& pair, const PolarBias& b) {
  const Vec3 p = pair.adsb_enu_m - b.time_offset_s * pair.adsb_vel_enu_mps;
  const Polar t = enu_to_polar(p);
  return {b.range_gain * t.range_m + b.range_offset_m, wrap_360(t.azimuth_deg + b.azimuth_offset_deg),
          t.elevation_deg + b.elevation_offset_deg};
}

Eigen::Matrix<double, 3, kPolarParams> polar_model_jacobian(const MatchedPair& pair, const PolarBias& bias) {
  PairData d;
  relinearise(pair, d, bias.time_offset_s);
  const Lin l = evaluate(d, to_internal(bias), bias.time_offset_s);
  Eigen::Matrix<double, 3, kPolarParams> j = Eigen::Matrix<double, 3, kPolarParams>::Zero();
  j(0, 0) = 1.0;
  j(0, 1) = l.j01;
  j(0, 4) = l.j04;
  j(1, 2) = 1.0;
  j(1, 4) = l.j14;
  j(2, 3) = 1.0;
  j(2, 4) = l.j24;
  return j;
}

namespace {

// The data of one fit with its Δt linearisation reference.
struct Problem {
  const PairSubset* pairs = nullptr;
  std::vector<std::uint32_t> index;  // the pairs of this problem, indices into *pairs
  std::vector<PairData> data;        // their linearisation, same order
  double dt_ref = 0.0;
  double kappa = 0.0;  // max |v|/r: how fast the model moves with Δt

  void relinearise_at(double dt) {
    dt_ref = dt;
    data.resize(index.size());
    for (std::size_t k = 0; k < index.size(); ++k) relinearise((*pairs)[index[k]], data[k], dt_ref);
  }
  void maybe_relinearise(double dt) {
    if (std::abs(dt - dt_ref) * kappa > 1e-4) relinearise_at(dt);
  }
};

}  // namespace

PolarFit estimate_polar_bias(const PairSubset& pairs, const Prior& prior,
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
  PolarVector unit;  // output units (m, 1, deg, deg, s) = internal × unit
  unit << 1.0, 1.0, 1.0 / kDeg, 1.0 / kDeg, 1.0;
  const PolarVector out_scale = scale.cwiseProduct(unit);
  fit.bias = prior.polar_mean;
  fit.held.fill(true);
  for (int j = 0; j < kPolarParams; ++j) fit.covariance(j, j) = fit.crlb(j, j) = out_scale[j] * out_scale[j];
  if (n < 10) return fit;

  PolarVector th = cfg.initial ? to_internal(*cfg.initial) : prior_mean;
  Free free = cfg.estimate;
  for (int j = 0; j < kPolarParams; ++j)
    if (!free[static_cast<std::size_t>(j)]) th[j] = prior_mean[j];

  // All pairs (or a strided subsample of max_pairs), and a strided subsample of those for the
  // coarse stage.
  Problem full, coarse;
  full.pairs = coarse.pairs = &pairs;
  full.index.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::uint32_t>(k * n_all / n);
    full.index[k] = i;
    const MatchedPair& p = pairs[i];
    full.kappa = std::max(full.kappa, p.adsb_vel_enu_mps.norm() / std::max(p.adsb_enu_m.norm(), 1.0));
  }
  const std::size_t n_coarse = std::min<std::size_t>(n, kCoarsePairs);
  coarse.index.resize(n_coarse);
  for (std::size_t k = 0; k < n_coarse; ++k) coarse.index[k] = full.index[k * n / n_coarse];
  coarse.kappa = full.kappa;
  coarse.relinearise_at(th[4]);
  const double coarse_gain = static_cast<double>(n) / static_cast<double>(n_coarse);

  Vec3 sigma(prior.range_sigma_m, prior.azimuth_sigma_deg * kDeg, prior.elevation_sigma_deg * kDeg);
  std::vector<double> c0, c1, c2, scratch;
  // σ per axis = 1.4826·MAD of the residuals of (≤ max_sub strided pairs of) `pb` at th.
  auto estimate_sigma = [&](const Problem& pb, std::size_t max_sub) {
    const std::size_t np = pb.data.size();
    const std::size_t m = (max_sub == 0 || max_sub >= np) ? np : max_sub;
    c0.resize(m);
    c1.resize(m);
    c2.resize(m);
    for (std::size_t i = 0; i < m; ++i) {
      const Vec3 e = evaluate(pb.data[i * np / m], th, pb.dt_ref).e;
      c0[i] = e[0];
      c1[i] = e[1];
      c2[i] = e[2];
    }
    sigma = Vec3(mad_sigma(c0, scratch), mad_sigma(c1, scratch), mad_sigma(c2, scratch))
                .cwiseMax(Vec3::Constant(1e-12));
  };
  // Normalised information Σ Jₙᵀ diag(1/σ²) Jₙ of `pb` at th.
  auto information = [&](const Problem& pb) {
    PolarMatrix f = PolarMatrix::Zero();
    const Vec3 w = sigma.cwiseAbs2().cwiseInverse();
    for (const PairData& d : pb.data) add(evaluate(d, th, pb.dt_ref), w, f, nullptr);
    return finish(f, scale);
  };
  // Gauss–Newton / Huber IRLS on `pb` from th; returns false if the system is not solvable.
  int total_it = 0;
  auto solve = [&](Problem& pb, bool first_plain, int max_it, double tol) {
    const std::vector<int> idx = free_indices(free);
    if (idx.empty()) {
      fit.converged = true;
      return true;
    }
    fit.converged = false;
    for (int it = 0; it < max_it; ++it) {
      ++total_it;
      // From the prior the first iteration is plain least squares with the nominal σ (the
      // residuals still contain the whole bias); then Huber IRLS with the MAD scale.
      const bool robust = it > 0 || !first_plain;
      if (robust) estimate_sigma(pb, kScalePairs);
      PolarMatrix h = PolarMatrix::Zero();
      PolarVector g = PolarVector::Zero();
      const Vec3 inv_s2 = sigma.cwiseAbs2().cwiseInverse();
      for (const PairData& d : pb.data) {
        const Lin l = evaluate(d, th, pb.dt_ref);
        Vec3 w = inv_s2;
        if (robust)
          for (int k = 0; k < 3; ++k) w[k] *= huber_weight(l.e[k] / sigma[k], cfg.huber_k);
        add(l, w, h, &g);
      }
      const PolarMatrix hn = finish(h, scale);
      const PolarVector gn = scale.cwiseProduct(g);
      const Eigen::MatrixXd hs = sub(hn, idx);
      Eigen::VectorXd gs(static_cast<Eigen::Index>(idx.size()));
      for (std::size_t a = 0; a < idx.size(); ++a) gs[static_cast<Eigen::Index>(a)] = gn[idx[a]];
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(hs);
      if (ldlt.info() != Eigen::Success) return false;
      const Eigen::VectorXd step = ldlt.solve(gs);
      if (!step.allFinite()) return false;
      for (std::size_t a = 0; a < idx.size(); ++a)
        th[idx[a]] += scale[idx[a]] * step[static_cast<Eigen::Index>(a)];
      pb.maybe_relinearise(th[4]);
      // Converged when every parameter moved by < `tolerance` of its current standard error.
      const Eigen::VectorXd sd =
          ldlt.solve(Eigen::MatrixXd::Identity(hs.rows(), hs.cols())).diagonal().cwiseSqrt();
      if (robust && (step.cwiseAbs().array() < tol * sd.array()).all()) {
        fit.converged = true;
        break;
      }
    }
    return true;
  };
  auto hold_at_prior = [&]() {
    for (int k = 0; k < kPolarParams; ++k)
      if (!free[static_cast<std::size_t>(k)]) th[k] = prior_mean[k];
  };

  // Observability with the nominal noise before fitting (coarse information scaled to all).
  hold_unobservable(coarse_gain * information(coarse), free, cfg.unobservable_ratio);
  hold_at_prior();

  // Coarse stage on the subsample, then the full data from there (one exact relinearisation).
  if (!solve(coarse, !cfg.initial.has_value(), cfg.max_iterations, 4.0 * cfg.tolerance)) return fit;
  full.relinearise_at(th[4]);
  for (int outer = 0; outer < 4; ++outer) {
    if (!solve(full, false, cfg.max_iterations, cfg.tolerance)) return fit;
    estimate_sigma(full, kFinalScalePairs);
    // Re-check observability with the estimated noise; refit if something else must be held.
    Free again = free;
    hold_unobservable(information(full), again, cfg.unobservable_ratio);
    if (again == free) break;
    free = again;
    hold_at_prior();
    full.maybe_relinearise(th[4]);
  }
  fit.iterations = total_it;
  const std::vector<PairData>& data = full.data;
  const double dt_ref = full.dt_ref;

  // Information (CRLB), and the Huber sandwich A⁻¹BA⁻¹, at the estimate, all parameters.
  PolarMatrix f = PolarMatrix::Zero(), a = PolarMatrix::Zero(), b = PolarMatrix::Zero();
  std::size_t outside = 0;
  {
    const Vec3 inv_s2 = sigma.cwiseAbs2().cwiseInverse();
    for (const PairData& d : data) {
      const Lin l = evaluate(d, th, dt_ref);
      Vec3 dpsi, psi2;
      for (int k = 0; k < 3; ++k) {
        const double u = l.e[k] / sigma[k];
        const bool inside = std::abs(u) <= cfg.huber_k;
        outside += inside ? 0 : 1;
        dpsi[k] = inside ? inv_s2[k] : 0.0;
        const double psi = inside ? u : std::copysign(cfg.huber_k, u);
        psi2[k] = psi * psi * inv_s2[k];
      }
      add(l, inv_s2, f, nullptr);
      add(l, dpsi, a, nullptr);
      add(l, psi2, b, nullptr);
    }
  }
  const PolarMatrix fn = finish(f, scale), an = finish(a, scale), bn = finish(b, scale);
  fit.downweighted_share = static_cast<double>(outside) / (3.0 * static_cast<double>(n));
  {
    const Eigen::SelfAdjointEigenSolver<PolarMatrix> es(fn);
    const PolarVector inv_l = es.eigenvalues().cwiseMax(1e-12).cwiseInverse();
    const PolarMatrix pinv = es.eigenvectors() * inv_l.asDiagonal() * es.eigenvectors().transpose();
    fit.relative_bound = pinv.diagonal().cwiseSqrt().cwiseMin(1e6);
  }

  const std::vector<int> idx = free_indices(free);
  fit.covariance.setZero();
  fit.crlb.setZero();
  if (!idx.empty()) {
    const Eigen::MatrixXd fs = sub(fn, idx), as = sub(an, idx), bs = sub(bn, idx);
    const auto k = static_cast<Eigen::Index>(idx.size());
    const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(k, k);
    const Eigen::MatrixXd crlb = fs.ldlt().solve(eye);
    const Eigen::MatrixXd ainv = as.ldlt().solve(eye);
    const Eigen::MatrixXd cov = floor_to_bound(ainv * bs * ainv.transpose(), crlb);
    if (!crlb.allFinite() || !cov.allFinite()) return fit;
    for (Eigen::Index r = 0; r < k; ++r)
      for (Eigen::Index c = 0; c < k; ++c) {
        const int ir = idx[static_cast<std::size_t>(r)], ic = idx[static_cast<std::size_t>(c)];
        const double s = out_scale[ir] * out_scale[ic];
        fit.crlb(ir, ic) = crlb(r, c) * s;
        fit.covariance(ir, ic) = cov(r, c) * s;
      }
  }
  for (int j = 0; j < kPolarParams; ++j) {
    fit.held[static_cast<std::size_t>(j)] = !free[static_cast<std::size_t>(j)];
    if (!free[static_cast<std::size_t>(j)]) {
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
