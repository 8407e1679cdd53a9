#include "registration/ransac.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace radreg {
namespace {

// Smallest altitude of the triangle (a, b, c): 2·area / longest side.
double smallest_altitude(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double area2 = (b - a).cross(c - a).norm();
  const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  return longest > 0.0 ? area2 / longest : 0.0;
}

}  // namespace

RansacResult ransac_align(std::span<const Vec3> from, std::span<const Vec3> to,
                          const RansacConfig& cfg, Rng& rng) {
  RansacResult res;
  const std::size_t n = std::min(from.size(), to.size());
  if (n == 0) return res;
  const double tau = cfg.inlier_distance_m, tau2 = tau * tau;
  const double min_spread = cfg.min_sample_spread_m > 0.0 ? cfg.min_sample_spread_m : 2.0 * tau;

  // Strided subsample for scoring hypotheses.
  std::vector<std::size_t> eval;
  const std::size_t m = (cfg.max_points == 0 || cfg.max_points >= n) ? n : cfg.max_points;
  eval.reserve(m);
  for (std::size_t k = 0; k < m; ++k) eval.push_back(k * n / m);

  auto score = [&](const RigidTransform& t, std::size_t& inl) {
    double s = 0.0;
    inl = 0;
    for (std::size_t i : eval) {
      const double d2 = (to[i] - t.apply(from[i])).squaredNorm();
      if (d2 < tau2) {
        ++inl;
        s += d2;
      } else {
        s += tau2;
      }
    }
    return s;
  };

  RigidTransform best;
  double best_score = std::numeric_limits<double>::infinity();
  int needed = cfg.iterations;
  bool have_sample = false;
  // Up to 3 draws per hypothesis slot to find a non-degenerate sample.
  if (n >= 3) {
    for (int it = 0, draws = 0; it < needed && draws < 3 * cfg.iterations; ++draws) {
      std::array<std::size_t, 3> s{rng.index(n), rng.index(n), rng.index(n)};
      if (s[0] == s[1] || s[1] == s[2] || s[0] == s[2]) continue;
      if (smallest_altitude(to[s[0]], to[s[1]], to[s[2]]) < min_spread) continue;
      ++it;
      have_sample = true;
      const std::array<Vec3, 3> f{from[s[0]], from[s[1]], from[s[2]]};
      const std::array<Vec3, 3> g{to[s[0]], to[s[1]], to[s[2]]};
      const RigidTransform h = kabsch(f, g);
      std::size_t inl = 0;
      const double sc = score(h, inl);
      ++res.hypotheses;
      if (sc < best_score) {
        best_score = sc;
        best = h;
        const double w = static_cast<double>(inl) / static_cast<double>(eval.size());
        const double p_all = w * w * w;
        if (p_all >= 1.0 - 1e-12) {
          needed = cfg.min_iterations;
        } else if (p_all > 0.0) {
          const double k = std::log(1.0 - cfg.confidence) / std::log(1.0 - p_all);
          needed = std::clamp(static_cast<int>(std::ceil(k)), cfg.min_iterations, cfg.iterations);
        }
      }
    }
  }
  if (!have_sample) {
    // Degenerate (collinear) cloud: translation-only 1-point hypotheses.
    res.translation_only = true;
    int count = std::min<int>(cfg.iterations, static_cast<int>(n));
    for (int it = 0; it < count; ++it) {
      const std::size_t i = rng.index(n);
      RigidTransform h;
      h.translation_m = to[i] - from[i];
      std::size_t inl = 0;
      const double sc = score(h, inl);
      ++res.hypotheses;
      if (sc < best_score) {
        best_score = sc;
        best = h;
        const double w = static_cast<double>(inl) / static_cast<double>(eval.size());
        if (w >= 1.0 - 1e-12) {
          count = std::min(count, cfg.min_iterations);
        } else if (w > 0.0) {
          const double k = std::log(1.0 - cfg.confidence) / std::log(1.0 - w);
          count = std::min(count, std::max(cfg.min_iterations, static_cast<int>(std::ceil(k))));
        }
      }
    }
  }

  // Refit on all inliers of the best hypothesis (two rounds: the inlier set may grow).
  std::vector<Vec3> fi, ti;
  fi.reserve(n);
  ti.reserve(n);
  RigidTransform cur = best;
  for (int round = 0; round < 2; ++round) {
    fi.clear();
    ti.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if ((to[i] - cur.apply(from[i])).squaredNorm() < tau2) {
        fi.push_back(from[i]);
        ti.push_back(to[i]);
      }
    }
    if (fi.empty()) break;
    cur = refine_rigid(fi, ti, cur, cfg.rotation_prior_weight_m2, 1);
  }
  std::size_t inl = 0;
  for (std::size_t i = 0; i < n; ++i)
    if ((to[i] - cur.apply(from[i])).squaredNorm() < tau2) ++inl;
  res.transform = cur;
  res.inliers = inl;
  res.inlier_share = static_cast<double>(inl) / static_cast<double>(n);
  res.success = res.inlier_share >= cfg.min_inlier_share;
  return res;
}

}  // namespace radreg
