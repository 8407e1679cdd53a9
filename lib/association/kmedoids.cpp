#include "types/random.hpp"
#include "association/kmedoids.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace radreg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();


struct State {
  const Eigen::Ref<const Eigen::MatrixXd>& d;
  std::size_t n;
  std::vector<std::size_t> med;   // medoid point indices, by slot
  std::vector<int> near;          // slot of the nearest medoid
  std::vector<double> dn, ds;     // distance to nearest and second-nearest medoid

  void assign() {
    for (std::size_t o = 0; o < n; ++o) {
      double b = kInf, s = kInf;
      int bi = 0;
      for (std::size_t m = 0; m < med.size(); ++m) {
        const double v = d(static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(med[m]));
        if (v < b) {
          s = b;
          b = v;
          bi = static_cast<int>(m);
        } else if (v < s) {
          s = v;
        }
      }
      near[o] = bi;
      dn[o] = b;
      ds[o] = s;
    }
  }
  double cost() const { return std::accumulate(dn.begin(), dn.end(), 0.0); }
};

void build_init(State& st, std::size_t k) {
  const auto& d = st.d;
  const std::size_t n = st.n;
  std::vector<double> best(n, kInf);  // current distance of each point to the chosen medoids
  std::vector<char> is_med(n, 0);
  for (std::size_t step = 0; step < k; ++step) {
    double best_gain = -kInf;
    std::size_t pick = 0;
    for (std::size_t c = 0; c < n; ++c) {
      if (is_med[c]) continue;
      double g = 0.0;  // reduction of the total distance if c is added (first step: -cost)
      for (std::size_t o = 0; o < n; ++o) {
        const double v = d(static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(c));
        g += step == 0 ? -v : std::max(0.0, best[o] - v);
      }
      if (g > best_gain) {
        best_gain = g;
        pick = c;
      }
    }
    is_med[pick] = 1;
    st.med.push_back(pick);
    for (std::size_t o = 0; o < n; ++o) {
      best[o] = std::min(best[o], d(static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(pick)));
    }
  }
}

void random_init(State& st, std::size_t k, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::size_t> idx(st.n);
  std::iota(idx.begin(), idx.end(), 0);
  for (std::size_t i = 0; i < k; ++i) {  // partial Fisher-Yates
    std::swap(idx[i], idx[i + rng.index(st.n - i)]);
    st.med.push_back(idx[i]);
  }
}

KMedoidsResult run(const Eigen::Ref<const Eigen::MatrixXd>& d, int k_in, const KMedoidsOptions& opt) {
  KMedoidsResult r;
  const std::size_t n = static_cast<std::size_t>(d.rows());
  if (n == 0) return r;
  const std::size_t k = static_cast<std::size_t>(std::clamp<long>(k_in, 1, static_cast<long>(n)));
  State st{d, n, {}, std::vector<int>(n), std::vector<double>(n), std::vector<double>(n)};

  if (k == 1) {
    // Exact: the point with the least total distance to all others.
    Eigen::Index best = 0;
    d.colwise().sum().minCoeff(&best);
    st.med.push_back(static_cast<std::size_t>(best));
  } else if (opt.init == KMedoidsInit::kRandom) {
    random_init(st, k, opt.seed);
  } else {
    build_init(st, k);
  }
  st.assign();

  if (k > 1 && k < n) {
    std::vector<char> is_med(n, 0);
    for (auto m : st.med) is_med[m] = 1;
    std::vector<double> removal(k), delta(k);
    auto update_removal = [&] {
      std::fill(removal.begin(), removal.end(), 0.0);
      for (std::size_t o = 0; o < n; ++o) removal[static_cast<std::size_t>(st.near[o])] += st.ds[o] - st.dn[o];
    };
    update_removal();
    double total = st.cost();
    std::size_t since_swap = 0, c = 0;
    int passes = 0;
    while (since_swap < n && passes < opt.max_passes) {
      if (!is_med[c]) {
        delta = removal;
        double acc = 0.0;
        for (std::size_t o = 0; o < n; ++o) {
          const double v = d(static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(c));
          const auto m = static_cast<std::size_t>(st.near[o]);
          if (v < st.dn[o]) {
            acc += v - st.dn[o];
            delta[m] += st.dn[o] - st.ds[o];
          } else if (v < st.ds[o]) {
            delta[m] += v - st.ds[o];
          }
        }
        const auto mbest = static_cast<std::size_t>(
            std::min_element(delta.begin(), delta.end()) - delta.begin());
        const double change = delta[mbest] + acc;
        if (change < -1e-12 * (1.0 + total)) {
          is_med[st.med[mbest]] = 0;
          is_med[c] = 1;
          st.med[mbest] = c;
          st.assign();
          update_removal();
          total = st.cost();
          ++r.swaps;
          since_swap = 0;
        } else {
          ++since_swap;
        }
      } else {
        ++since_swap;
      }
      if (++c == n) {
        c = 0;
        ++passes;
      }
    }
    r.passes = passes;
  }

  // Medoids in index order (canonical order when called through kmedoids()), labels by slot.
  std::vector<std::size_t> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return st.med[a] < st.med[b]; });
  for (std::size_t p = 0; p < k; ++p) r.medoids.push_back(st.med[order[p]]);
  // Recompute labels so that ties go to the first medoid in that order (deterministic).
  r.labels.resize(n);
  r.total_distance = 0.0;
  for (std::size_t o = 0; o < n; ++o) {
    double b = kInf;
    int bp = 0;
    for (std::size_t p = 0; p < k; ++p) {
      const double v = d(static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(r.medoids[p]));
      if (v < b) {
        b = v;
        bp = static_cast<int>(p);
      }
    }
    r.labels[o] = bp;
    r.total_distance += b;
  }
  return r;
}

}  // namespace

KMedoidsResult kmedoids_from_distances(const Eigen::Ref<const Eigen::MatrixXd>& distances, int k,
                                       const KMedoidsOptions& options) {
  return run(distances, k, options);
}

KMedoidsResult kmedoids(const Eigen::Ref<const Eigen::MatrixXd>& points, int k,
                        const KMedoidsOptions& options) {
  const Eigen::Index n = points.cols();
  std::vector<Eigen::Index> perm(static_cast<std::size_t>(n));
  std::iota(perm.begin(), perm.end(), 0);
  std::stable_sort(perm.begin(), perm.end(), [&](Eigen::Index a, Eigen::Index b) {
    for (Eigen::Index r = 0; r < points.rows(); ++r) {
      if (points(r, a) != points(r, b)) return points(r, a) < points(r, b);
    }
    return false;
  });
  Eigen::MatrixXd d(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    d(i, i) = 0.0;
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double v = (points.col(perm[static_cast<std::size_t>(i)]) -
                        points.col(perm[static_cast<std::size_t>(j)])).norm();
      d(i, j) = v;
      d(j, i) = v;
    }
  }
  KMedoidsResult c = run(d, k, options);
  KMedoidsResult r;
  r.total_distance = c.total_distance;
  r.swaps = c.swaps;
  r.passes = c.passes;
  for (auto m : c.medoids) r.medoids.push_back(static_cast<std::size_t>(perm[m]));
  r.labels.resize(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < c.labels.size(); ++i) {
    r.labels[static_cast<std::size_t>(perm[i])] = c.labels[i];
  }
  return r;
}

}  // namespace radreg
