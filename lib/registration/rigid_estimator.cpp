#include "registration/rigid_estimator.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "registration/random.hpp"
#include "registration/rigid_fit.hpp"
#include "registration/robust.hpp"

namespace radreg {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// Accumulates Jᵀ diag(w) J and Jᵀ diag(w) e for J = [−[d]×, I] (3×6), w per ENU axis.
void accumulate(const Vec3& d, const Vec3& w, const Vec3& e, Mat6& h, Vec6& g) {
  const Mat3 s = skew(d);
  const Mat3 jw = -s;  // ∂h/∂δω
  const Mat3 jwt_w = jw.transpose() * w.asDiagonal();
  h.block<3, 3>(0, 0).noalias() += jwt_w * jw;
  h.block<3, 3>(0, 3).noalias() += jwt_w;
  h.block<3, 3>(3, 3).diagonal() += w;
  g.head<3>().noalias() += jwt_w * e;
  g.tail<3>() += w.cwiseProduct(e);
}

void symmetrise(Mat6& h) {
  h.block<3, 3>(3, 0) = h.block<3, 3>(0, 3).transpose();
}

}  // namespace

std::vector<TrackCandidate> rigid_candidates(std::span<const TrackCloud> clouds,
                                             const RigidEstimatorConfig& cfg, const Prior& prior) {
  std::vector<TrackCandidate> out;
  out.reserve(clouds.size());
  const double rot_scale = prior.rotation_scale_deg * kDeg;
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    const TrackCloud& c = clouds[k];
    if (c.radar_enu_m.size() < std::max<std::size_t>(cfg.min_track_points, 3)) continue;
    // Nominal per-axis σ at the track's median range (elevation of a typical point).
    const double el = enu_to_polar(c.adsb_enu_m[c.adsb_enu_m.size() / 2]).elevation_deg;
    const double s = nominal_axis_sigma_m(prior, c.median_range_m, el);
    const double lambda = cfg.rotation_prior && rot_scale > 0.0 ? (s * s) / (rot_scale * rot_scale) : 0.0;

    RansacConfig rc = cfg.ransac;
    if (rc.inlier_distance_m <= 0.0) rc.inlier_distance_m = cfg.inlier_sigmas * std::sqrt(3.0) * s;
    if (cfg.rotation_prior) rc.rotation_prior_weight_m2 = lambda;
    IcpConfig ic = cfg.icp;
    if (cfg.rotation_prior) ic.rotation_prior_weight_m2 = lambda;

    Rng rng(cfg.seed * 0x9E3779B97F4A7C15ULL + 0x632BE59BD9B4E019ULL * (k + 1));
    // Alignment radar → ADS-B (the correction); the bias is its inverse.
    const RansacResult r = ransac_align(c.radar_enu_m, c.adsb_enu_m, rc, rng);
    const IcpResult icp = icp_align(c.radar_enu_m, c.adsb_enu_m, r.transform, ic);

    TrackCandidate t;
    t.track_number = c.track_number;
    t.icao24 = c.icao24;
    t.points = c.radar_enu_m.size();
    t.bias = to_bias(icp.transform.inverse());
    t.ransac_success = r.success;
    t.ransac_translation_only = r.translation_only;
    t.ransac_inlier_share = r.inlier_share;
    t.icp_iterations = icp.iterations;
    t.icp_converged = icp.converged;
    t.icp_rms_m = icp.rms_m;
    out.push_back(t);
  }
  return out;
}

RigidFit fit_rigid_bias(std::span<const MatchedPair> pairs,
                        std::span<const TrackCandidate> candidates,
                        const RigidEstimatorConfig& cfg, const Prior& prior) {
  RigidFit fit;
  fit.candidates.assign(candidates.begin(), candidates.end());
  fit.tracks_used = candidates.size();
  if (candidates.empty() || pairs.size() < 6) return fit;

  // Pair data for the GA fitness and the refit.
  const std::size_t n_all = pairs.size();
  const std::size_t n = (cfg.max_refine_pairs == 0 || cfg.max_refine_pairs >= n_all)
                            ? n_all : cfg.max_refine_pairs;
  std::vector<Vec3> meas(n), adsb(n);
  std::vector<double> sig(n);
  for (std::size_t k = 0; k < n; ++k) {
    const MatchedPair& p = pairs[k * n_all / n];
    meas[k] = polar_to_enu(p.radar);
    adsb[k] = p.adsb_enu_m;
    sig[k] = nominal_axis_sigma_m(prior, p.radar.range_m, p.radar.elevation_deg);
  }
  fit.pairs_used = n;

  std::vector<RigidBias> cand;
  cand.reserve(candidates.size());
  for (const TrackCandidate& c : candidates) cand.push_back(c.bias);
  const RigidFitness fitness(meas, adsb, sig, cfg.fitness_cap_sigmas, cfg.fitness_max_pairs);
  const GeneticResult ga = genetic_select(cand, fitness, cfg.genetic);
  fit.ga_bias = ga.best;
  fit.ga_fitness = ga.best_fitness;
  fit.ga_nearest_candidate = ga.nearest_candidate;
  fit.ga_generations = ga.generations;

  // Huber-weighted Gauss–Newton on all pairs: meas ≈ R·adsb + t + N(0, diag σ²).
  Mat3 rot = ga.best.rotation;
  Vec3 tr = ga.best.translation_m;
  std::vector<double> ex(n), ey(n), ez(n), scratch;
  Vec3 sigma = Vec3::Ones();
  auto residuals = [&]() {
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 e = meas[i] - rot * adsb[i] - tr;
      ex[i] = e.x();
      ey[i] = e.y();
      ez[i] = e.z();
    }
    sigma = Vec3(mad_sigma(ex, scratch), mad_sigma(ey, scratch), mad_sigma(ez, scratch))
                .cwiseMax(Vec3::Constant(1e-3));
  };
  residuals();
  const int iters = cfg.refine ? cfg.refine_iterations : 0;
  Vec3 c = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) c += rot * adsb[i];
  c /= static_cast<double>(n);
  for (int it = 0; it < iters; ++it) {
    Mat6 h = Mat6::Zero();
    Vec6 g = Vec6::Zero();
    const Vec3 inv_s2 = sigma.cwiseAbs2().cwiseInverse();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 e(ex[i], ey[i], ez[i]);
      const Vec3 u = e.cwiseQuotient(sigma);
      const Vec3 w(huber_weight(u.x(), cfg.huber_k) * inv_s2.x(),
                   huber_weight(u.y(), cfg.huber_k) * inv_s2.y(),
                   huber_weight(u.z(), cfg.huber_k) * inv_s2.z());
      accumulate(rot * adsb[i] - c, w, e, h, g);
    }
    symmetrise(h);
    const Vec6 delta = h.ldlt().solve(g);
    // Update, rotating about c: x ↦ exp(δω)(x − c) + c + δt'.
    const Mat3 dr = rotation_exp(delta.head<3>());
    rot = dr * rot;
    tr = dr * (tr - c) + c + delta.tail<3>();
    residuals();
    fit.refine_iterations = it + 1;
    // Converged when the step moves a point at the centroid's distance by < 1 mm.
    if (delta.head<3>().norm() * c.norm() + delta.tail<3>().norm() < 1e-3) break;
  }

  // Covariance (Huber sandwich) and CRLB at the estimate, centred parameters, then shifted to
  // the origin: δt = δt' + [c]× δω.
  Mat6 a = Mat6::Zero(), b = Mat6::Zero(), f = Mat6::Zero();
  Vec6 dummy = Vec6::Zero();
  const Vec3 inv_s2 = sigma.cwiseAbs2().cwiseInverse();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 e(ex[i], ey[i], ez[i]);
    const Vec3 d = rot * adsb[i] - c;
    Vec3 dpsi, psi2;
    for (int k = 0; k < 3; ++k) {
      const double u = e[k] / sigma[k];
      const bool inside = std::abs(u) <= cfg.huber_k;
      dpsi[k] = inside ? inv_s2[k] : 0.0;
      const double psi = inside ? u : (u > 0 ? cfg.huber_k : -cfg.huber_k);
      psi2[k] = psi * psi * inv_s2[k];
    }
    accumulate(d, dpsi, e, a, dummy);
    accumulate(d, psi2, e, b, dummy);
    accumulate(d, inv_s2, e, f, dummy);
  }
  symmetrise(a);
  symmetrise(b);
  symmetrise(f);
  Mat6 t = Mat6::Identity();
  t.block<3, 3>(3, 0) = skew(c);
  const Mat6 crlb_c = f.ldlt().solve(Mat6::Identity());
  const Mat6 ainv = a.ldlt().solve(Mat6::Identity());
  const Mat6 sandwich = ainv * b * ainv.transpose();
  const Mat6 crlb_o = t * crlb_c * t.transpose();
  const Mat6 cov_o = t * sandwich * t.transpose();
  fit.crlb = 0.5 * (crlb_o + crlb_o.transpose());
  fit.covariance = floor_to_bound(cov_o, fit.crlb);
  fit.noise_sigma_m = sigma;
  fit.bias = {rot, tr};
  fit.valid = std::isfinite(fit.covariance.trace());
  return fit;
}

RigidFit fit_rigid_bias(std::span<const MatchedPair> pairs, const RigidEstimatorConfig& cfg,
                        const Prior& prior) {
  const std::vector<TrackCloud> clouds = group_by_track(pairs, cfg.min_track_points);
  const std::vector<TrackCandidate> cand = rigid_candidates(clouds, cfg, prior);
  return fit_rigid_bias(pairs, cand, cfg, prior);
}

}  // namespace radreg
