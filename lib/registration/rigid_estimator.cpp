#include "registration/rigid_estimator.hpp"

#include "registration/rigid_normal.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "registration/pair_subset.hpp"
#include "types/random.hpp"
#include "registration/rigid_fit.hpp"
#include "errormodel/robust.hpp"
#include "registration/covariance_bound.hpp"

namespace radreg {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
constexpr std::size_t kCoarsePairs = 4096;  // coarse stage of the refit
constexpr std::size_t kScalePairs = 1024;   // MAD scale during the iterations
constexpr std::size_t kFinalScalePairs = 8192;  // MAD scale of the final estimate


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

namespace {

// Huber ML refit from `start` (unless cfg.refine is false) and the covariance/CRLB at the
// result. meas[i] = polar_to_enu(pairs[i].radar).
void refine_and_covariance(const PairSubset& pairs, std::span<const Vec3> meas,
                           const RigidBias& start, const RigidEstimatorConfig& cfg, RigidFit& fit) {
  const std::size_t n = meas.size();
  // Huber-weighted Gauss–Newton: meas ≈ R·adsb + t + N(0, diag σ²), σ per ENU axis from the
  // residuals (1.4826·MAD). Coarse to fine: iterate on a strided subsample of ≤ kCoarsePairs
  // pairs, then on all pairs from there (typically 1–3 iterations).
  Mat3 rot = start.rotation;
  Vec3 tr = start.translation_m;
  std::vector<double> scratch, sx, sy, sz;
  Vec3 sigma = Vec3::Ones();
  // σ per axis from ≤ max_sub strided pairs of `idx` at (rot, tr).
  auto estimate_sigma = [&](std::span<const std::uint32_t> idx, std::size_t max_sub) {
    const std::size_t np = idx.size();
    const std::size_t ms = std::min(np, max_sub);
    sx.resize(ms);
    sy.resize(ms);
    sz.resize(ms);
    for (std::size_t k = 0; k < ms; ++k) {
      const std::size_t i = idx[k * np / ms];
      const Vec3 e = meas[i] - rot * pairs[i].adsb_enu_m - tr;
      sx[k] = e.x();
      sy[k] = e.y();
      sz[k] = e.z();
    }
    sigma = Vec3(mad_sigma(sx, scratch), mad_sigma(sy, scratch), mad_sigma(sz, scratch))
                .cwiseMax(Vec3::Constant(1e-3));
  };
  std::vector<std::uint32_t> all(n), coarse;
  for (std::size_t i = 0; i < n; ++i) all[i] = static_cast<std::uint32_t>(i);
  const std::size_t nc = std::min(n, kCoarsePairs);
  coarse.reserve(nc);
  for (std::size_t k = 0; k < nc; ++k) coarse.push_back(static_cast<std::uint32_t>(k * n / nc));

  Vec3 c = Vec3::Zero();  // rotation centre of the updates (any point; the centroid conditions best)
  for (std::size_t i = 0; i < n; ++i) c += rot * pairs[i].adsb_enu_m;
  c /= static_cast<double>(n);
  auto irls = [&](std::span<const std::uint32_t> idx, int max_it, double tol) {
    for (int it = 0; it < max_it; ++it) {
      estimate_sigma(idx, kScalePairs);
      RigidNormal6 ne;
      const Vec3 inv_s2 = sigma.cwiseAbs2().cwiseInverse();
      for (std::uint32_t i : idx) {
        const Vec3 q = rot * pairs[i].adsb_enu_m;
        const Vec3 e = meas[i] - q - tr;
        const Vec3 w(huber_weight(e.x() / sigma.x(), cfg.huber_k) * inv_s2.x(),
                     huber_weight(e.y() / sigma.y(), cfg.huber_k) * inv_s2.y(),
                     huber_weight(e.z() / sigma.z(), cfg.huber_k) * inv_s2.z());
        ne.add(q - c, w, e);
      }
      const Eigen::LDLT<Mat6> ldlt(ne.h());
      const Vec6 delta = ldlt.solve(ne.g());
      if (!delta.allFinite()) return;
      // Update, rotating about c: x ↦ exp(δω)(x − c) + c + δt'.
      const Mat3 dr = so3::exp(delta.head<3>());
      rot = dr * rot;
      tr = dr * (tr - c) + c + delta.tail<3>();
      ++fit.refine_iterations;
      // Converged when every parameter moved by < `tol` of its standard error.
      const Vec6 sd = ldlt.solve(Mat6::Identity()).diagonal().cwiseSqrt();
      if ((delta.cwiseAbs().array() < tol * sd.array()).all()) return;
    }
  };
  if (cfg.refine) {
    if (nc < n) irls(coarse, cfg.refine_iterations, 0.2);
    irls(all, cfg.refine_iterations, 0.05);
  }

  estimate_sigma(all, kFinalScalePairs);
  // Covariance (Huber sandwich) and CRLB at the estimate, centred parameters, then shifted to
  // the origin: δt = δt' + [c]× δω.
  RigidNormal6 na, nb, nf;
  const Vec3 inv_s2 = sigma.cwiseAbs2().cwiseInverse();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 q = rot * pairs[i].adsb_enu_m;
    const Vec3 e = meas[i] - q - tr;
    const Vec3 d = q - c;
    Vec3 dpsi, psi2;
    for (int k = 0; k < 3; ++k) {
      const double u = e[k] / sigma[k];
      const bool inside = std::abs(u) <= cfg.huber_k;
      dpsi[k] = inside ? inv_s2[k] : 0.0;
      const double psi = inside ? u : (u > 0 ? cfg.huber_k : -cfg.huber_k);
      psi2[k] = psi * psi * inv_s2[k];
    }
    na.add(d, dpsi, e);
    nb.add(d, psi2, e);
    nf.add(d, inv_s2, e);
  }
  const Mat6 a = na.h(), b = nb.h(), f = nf.h();
  Mat6 t = Mat6::Identity();
  t.block<3, 3>(3, 0) = so3::hat(c);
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
}

// The strided subsample of ≤ max_pairs pairs (0: all) as indices into `pairs`.
std::vector<std::uint32_t> strided(std::size_t n, std::size_t max_pairs) {
  const std::size_t m = (max_pairs == 0 || max_pairs >= n) ? n : max_pairs;
  std::vector<std::uint32_t> idx(m);
  for (std::size_t k = 0; k < m; ++k) idx[k] = static_cast<std::uint32_t>(k * n / m);
  return idx;
}

std::vector<Vec3> measured_enu(const PairSubset& pairs) {
  std::vector<Vec3> m;
  m.reserve(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) m.push_back(polar_to_enu(pairs[i].radar));
  return m;
}

}  // namespace

RigidFit fit_rigid_bias(const PairSubset& all_pairs, std::span<const TrackCandidate> candidates,
                        const RigidEstimatorConfig& cfg, const Prior& prior) {
  RigidFit fit;
  fit.candidates.assign(candidates.begin(), candidates.end());
  fit.tracks_used = candidates.size();
  if (candidates.empty() || all_pairs.size() < 6) return fit;

  // The pairs used (a strided subsample if max_refine_pairs is set), as a view of the source.
  std::vector<std::uint32_t> use;
  for (std::uint32_t k : strided(all_pairs.size(), cfg.max_refine_pairs))
    use.push_back(static_cast<std::uint32_t>(all_pairs.source_index(k)));
  const PairSubset pairs(all_pairs.source(), use);
  fit.pairs_used = pairs.size();

  // GA fitness on ≤ fitness_max_pairs strided pairs.
  std::vector<Vec3> fm, fa;
  std::vector<double> fs;
  for (std::uint32_t k : strided(pairs.size(), cfg.fitness_max_pairs)) {
    const MatchedPair& p = pairs[k];
    fm.push_back(polar_to_enu(p.radar));
    fa.push_back(p.adsb_enu_m);
    fs.push_back(nominal_axis_sigma_m(prior, p.radar.range_m, p.radar.elevation_deg));
  }
  std::vector<RigidBias> cand;
  cand.reserve(candidates.size());
  for (const TrackCandidate& c : candidates) cand.push_back(c.bias);
  const RigidFitness fitness(fm, fa, fs, cfg.fitness_cap_sigmas, 0);
  const GeneticResult ga = genetic_select(cand, fitness, cfg.genetic);
  fit.ga_bias = ga.best;
  fit.ga_fitness = ga.best_fitness;
  fit.ga_nearest_candidate = ga.nearest_candidate;
  fit.ga_generations = ga.generations;

  refine_and_covariance(pairs, measured_enu(pairs), ga.best, cfg, fit);
  return fit;
}

RigidFit refit_rigid_bias(const PairSubset& all_pairs, const RigidFit& start,
                          const RigidEstimatorConfig& cfg) {
  RigidFit fit = start;
  fit.valid = false;
  fit.refine_iterations = 0;
  if (all_pairs.size() < 6) return fit;
  std::vector<std::uint32_t> use;
  for (std::uint32_t k : strided(all_pairs.size(), cfg.max_refine_pairs))
    use.push_back(static_cast<std::uint32_t>(all_pairs.source_index(k)));
  const PairSubset pairs(all_pairs.source(), use);
  fit.pairs_used = pairs.size();
  refine_and_covariance(pairs, measured_enu(pairs), start.bias, cfg, fit);
  return fit;
}

RigidFit fit_rigid_bias(const PairSubset& pairs, const RigidEstimatorConfig& cfg,
                        const Prior& prior) {
  std::vector<MatchedPair> copy;
  std::span<const MatchedPair> span = pairs.source();
  if (pairs.size() != pairs.source().size()) {  // grouping needs contiguous pairs
    copy.reserve(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) copy.push_back(pairs[i]);
    span = copy;
  }
  const std::vector<TrackCloud> clouds = group_by_track(span, cfg.min_track_points);
  const std::vector<TrackCandidate> cand = rigid_candidates(clouds, cfg, prior);
  return fit_rigid_bias(pairs, cand, cfg, prior);
}

}  // namespace radreg
