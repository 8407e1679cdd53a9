#include "types/random.hpp"
#include "errormodel/gmm.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "errormodel/robust.hpp"

namespace radreg {
namespace {

constexpr double kLog2Pi = 1.8378770664093453;  // ln(2 pi)


struct Params {
  Eigen::ArrayXd w, mu, sigma;
};

// Initial parameters from centres: hard assignment to the nearest centre, then weights and
// standard deviations of the groups (floored; an empty group gets the overall spread).
Params from_centres(const Eigen::ArrayXd& x, std::vector<double> centres, double floor,
                    double spread) {
  std::sort(centres.begin(), centres.end());
  const auto k = static_cast<Eigen::Index>(centres.size());
  Params p{Eigen::ArrayXd::Zero(k), Eigen::ArrayXd::Zero(k), Eigen::ArrayXd::Zero(k)};
  Eigen::ArrayXd s1 = Eigen::ArrayXd::Zero(k), s2 = Eigen::ArrayXd::Zero(k);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::Index best = 0;
    for (Eigen::Index j = 1; j < k; ++j) {
      if (std::abs(x[i] - centres[static_cast<std::size_t>(j)]) <
          std::abs(x[i] - centres[static_cast<std::size_t>(best)])) {
        best = j;
      }
    }
    p.w[best] += 1.0;
    s1[best] += x[i];
    s2[best] += x[i] * x[i];
  }
  for (Eigen::Index j = 0; j < k; ++j) {
    if (p.w[j] > 0) {
      p.mu[j] = s1[j] / p.w[j];
      const double var = std::max(0.0, s2[j] / p.w[j] - p.mu[j] * p.mu[j]);
      p.sigma[j] = std::max(std::sqrt(var), floor);
    } else {
      p.mu[j] = centres[static_cast<std::size_t>(j)];
      p.sigma[j] = std::max(spread, floor);
    }
    p.w[j] = std::max(p.w[j], 1.0) / static_cast<double>(x.size() + k);
  }
  p.w /= p.w.sum();
  return p;
}

// EM from p; returns the log-likelihood, iterations and convergence.
struct EmResult {
  Params p;
  double ll = -std::numeric_limits<double>::infinity();
  int iterations = 0;
  bool converged = false;
};

// One pass over the data: log-likelihood of p and, for the M-step, the sufficient statistics
// (sum of responsibilities, of r x, of r x^2) per component. K <= kMaxK.
constexpr int kMaxK = 16;
struct Stats {
  double ll = 0.0;
  std::array<double, kMaxK> n{}, sx{}, sxx{};
};

Stats e_step(const Eigen::ArrayXd& x, const Params& p) {
  const auto k = static_cast<int>(p.w.size());
  std::array<double, kMaxK> c0{}, inv{};
  for (int j = 0; j < k; ++j) {
    c0[static_cast<std::size_t>(j)] = std::log(std::max(p.w[j], 1e-300)) - std::log(p.sigma[j]) - 0.5 * kLog2Pi;
    inv[static_cast<std::size_t>(j)] = 1.0 / p.sigma[j];
  }
  Stats st;
  std::array<double, kMaxK> t{};
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double xi = x[i];
    double m = -std::numeric_limits<double>::infinity();
    for (int j = 0; j < k; ++j) {
      const auto u = static_cast<std::size_t>(j);
      const double z = (xi - p.mu[j]) * inv[u];
      t[u] = c0[u] - 0.5 * z * z;
      m = std::max(m, t[u]);
    }
    double sum = 0.0;
    for (int j = 0; j < k; ++j) {
      const auto u = static_cast<std::size_t>(j);
      t[u] = std::exp(t[u] - m);
      sum += t[u];
    }
    st.ll += m + std::log(sum);
    const double is = 1.0 / sum;
    for (int j = 0; j < k; ++j) {
      const auto u = static_cast<std::size_t>(j);
      const double r = t[u] * is;
      st.n[u] += r;
      st.sx[u] += r * xi;
      st.sxx[u] += r * xi * xi;
    }
  }
  return st;
}

// EM from p on standardised data (so that sum r x^2 - n mu^2 loses no precision).
EmResult em(const Eigen::ArrayXd& x, Params p, double floor, const GmmConfig& c) {
  const auto n = static_cast<double>(x.size());
  const auto k = static_cast<int>(p.w.size());
  EmResult r;
  double prev = -std::numeric_limits<double>::infinity();
  for (int it = 1; it <= c.max_iterations; ++it) {
    const Stats st = e_step(x, p);
    r.iterations = it;
    if (std::abs(st.ll - prev) <= c.tolerance * n) {
      r.converged = true;
      break;
    }
    prev = st.ll;
    for (int j = 0; j < k; ++j) {  // M-step
      const auto u = static_cast<std::size_t>(j);
      p.w[j] = st.n[u] / n;
      if (st.n[u] < 1e-9 * n) continue;  // keep mu, sigma of a dead component
      p.mu[j] = st.sx[u] / st.n[u];
      const double var = std::max(0.0, st.sxx[u] / st.n[u] - p.mu[j] * p.mu[j]);
      p.sigma[j] = std::max(std::sqrt(var), floor);
    }
    p.w /= p.w.sum();
  }
  r.ll = e_step(x, p).ll;
  r.p = std::move(p);
  return r;
}

}  // namespace

double GaussianMixture1d::log_pdf(double x) const {
  double m = -std::numeric_limits<double>::infinity();
  std::vector<double> t(weights.size());
  for (std::size_t j = 0; j < weights.size(); ++j) {
    t[j] = std::log(std::max(weights[j], 1e-300)) - std::log(sigmas[j]) - 0.5 * kLog2Pi -
           0.5 * std::pow((x - means[j]) / sigmas[j], 2);
    m = std::max(m, t[j]);
  }
  if (!std::isfinite(m)) return m;
  double s = 0.0;
  for (double v : t) s += std::exp(v - m);
  return m + std::log(s);
}

double GaussianMixture1d::pdf(double x) const { return std::exp(log_pdf(x)); }

GmmFit fit_gmm(std::span<const double> data, int k_in, const GmmConfig& c) {
  GmmFit out;
  std::vector<double> v;
  v.reserve(data.size());
  for (double d : data) {
    if (std::isfinite(d)) v.push_back(d);
  }
  std::sort(v.begin(), v.end());
  out.n = v.size();
  if (v.empty()) return out;
  const int k = std::clamp(std::min(k_in, kMaxK), 1, static_cast<int>(v.size()));
  // Work on standardised data z = (x - median) / spread; results are mapped back at the end.
  const RobustSummary rs = robust_summary(v);
  const double spread = rs.mad_sigma > 0 ? rs.mad_sigma : (rs.stddev > 0 ? rs.stddev : 1.0);
  const double centre = rs.median;
  for (double& d : v) d = (d - centre) / spread;
  const Eigen::ArrayXd x = Eigen::Map<const Eigen::ArrayXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  const double floor = std::max({c.min_sigma / spread, c.min_sigma_fraction, 1e-9});

  Rng rng(c.seed * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(k));
  EmResult best;
  const std::size_t n = v.size();
  for (int r = 0; r < std::max(c.restarts, 1); ++r) {
    std::vector<double> centres;
    if (r == 0) {
      for (int j = 0; j < k; ++j) {
        const double q = (j + 0.5) / k;
        centres.push_back(v[std::min(n - 1, static_cast<std::size_t>(q * static_cast<double>(n)))]);
      }
    } else {  // k-means++ seeding
      centres.push_back(v[static_cast<std::size_t>(rng.uniform() * static_cast<double>(n))]);
      std::vector<double> d2(n);
      while (static_cast<int>(centres.size()) < k) {
        double total = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
          double m = std::numeric_limits<double>::infinity();
          for (double cc : centres) m = std::min(m, (v[i] - cc) * (v[i] - cc));
          d2[i] = m;
          total += m;
        }
        if (total <= 0.0) {  // fewer distinct values than k: any point will do
          centres.push_back(v[static_cast<std::size_t>(rng.uniform() * static_cast<double>(n))]);
          continue;
        }
        double u = rng.uniform() * total;
        std::size_t pick = n - 1;
        for (std::size_t i = 0; i < n; ++i) {
          u -= d2[i];
          if (u < 0) {
            pick = i;
            break;
          }
        }
        centres.push_back(v[pick]);
      }
    }
    EmResult e = em(x, from_centres(x, centres, floor, 1.0), floor, c);
    if (e.ll > best.ll) best = std::move(e);
  }

  // Sort components by mean.
  std::vector<Eigen::Index> order(static_cast<std::size_t>(k));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](Eigen::Index a, Eigen::Index b) { return best.p.mu[a] < best.p.mu[b]; });
  for (Eigen::Index j : order) {
    out.mixture.weights.push_back(best.p.w[j]);
    out.mixture.means.push_back(centre + spread * best.p.mu[j]);
    out.mixture.sigmas.push_back(spread * best.p.sigma[j]);
  }
  out.log_likelihood = best.ll - static_cast<double>(n) * std::log(spread);  // density of x
  out.bic = -2.0 * out.log_likelihood + (3.0 * k - 1.0) * std::log(static_cast<double>(n));
  out.iterations = best.iterations;
  out.converged = best.converged;
  return out;
}

GmmSelection select_gmm(std::span<const double> x, const GmmConfig& c) {
  GmmSelection s;
  std::size_t n = 0;
  for (double d : x) n += std::isfinite(d) ? 1 : 0;
  for (int k = std::max(c.k_min, 1); k <= c.k_max; ++k) {
    if (static_cast<std::size_t>(k) > n) break;
    s.fits.push_back(fit_gmm(x, k, c));
    s.bic.push_back(s.fits.back().bic);
  }
  if (s.fits.empty()) return s;
  const auto best = static_cast<std::size_t>(std::min_element(s.bic.begin(), s.bic.end()) - s.bic.begin());
  s.best = s.fits[best];
  s.k = s.best.mixture.k();
  return s;
}

}  // namespace radreg
