#include "registration/genetic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "types/random.hpp"
#include "registration/rigid_fit.hpp"

namespace radreg {

RigidFitness::RigidFitness(std::span<const Vec3> measured, std::span<const Vec3> adsb,
                           std::span<const double> axis_sigma_m, double cap_sigmas,
                           std::size_t max_pairs)
    : cap2_(cap_sigmas * cap_sigmas) {
  const std::size_t n = std::min({measured.size(), adsb.size(), axis_sigma_m.size()});
  const std::size_t m = (max_pairs == 0 || max_pairs >= n) ? n : max_pairs;
  m_.reserve(m);
  a_.reserve(m);
  inv_s2_.reserve(m);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = k * n / m;
    m_.push_back(measured[i]);
    a_.push_back(adsb[i]);
    inv_s2_.push_back(1.0 / (axis_sigma_m[i] * axis_sigma_m[i]));
  }
}

double RigidFitness::operator()(const RigidBias& b) const {
  if (m_.empty()) return std::numeric_limits<double>::infinity();
  double s = 0.0;
  for (std::size_t i = 0; i < m_.size(); ++i) {
    const double u2 = (m_[i] - b.rotation * a_[i] - b.translation_m).squaredNorm() * inv_s2_[i];
    s += std::min(u2, cap2_);
  }
  return s / static_cast<double>(m_.size());
}

namespace {

using Genome = Eigen::Matrix<double, 6, 1>;

Genome encode(const RigidBias& b) {
  Genome g;
  g.head<3>() = so3::log(b.rotation);
  g.tail<3>() = b.translation_m;
  return g;
}

RigidBias decode(const Genome& g) { return {so3::exp(g.head<3>()), g.tail<3>()}; }

// Robust spread of each gene over a set of genomes: 1.4826 × median absolute deviation.
Genome robust_spread(const std::vector<Genome>& gs) {
  Genome out = Genome::Zero();
  if (gs.empty()) return out;
  std::vector<double> v(gs.size());
  for (int j = 0; j < 6; ++j) {
    for (std::size_t i = 0; i < gs.size(); ++i) v[i] = gs[i][j];
    auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    const double med = *mid;
    for (double& x : v) x = std::abs(x - med);
    std::nth_element(v.begin(), mid, v.end());
    out[j] = 1.4826 * *mid;
  }
  return out;
}

}  // namespace

GeneticResult genetic_select(std::span<const RigidBias> candidates, const RigidFitness& fitness,
                             const GeneticConfig& cfg) {
  GeneticResult res;
  res.best_fitness = std::numeric_limits<double>::infinity();
  const std::size_t nc = candidates.size();
  if (nc == 0) return res;

  std::vector<Genome> cand(nc);
  res.candidate_fitness.resize(nc);
  for (std::size_t i = 0; i < nc; ++i) {
    cand[i] = encode(candidates[i]);
    res.candidate_fitness[i] = fitness(candidates[i]);
  }
  res.evaluations = nc;

  Genome floor;
  floor << cfg.min_rotation_step_rad, cfg.min_rotation_step_rad, cfg.min_rotation_step_rad,
      cfg.min_translation_step_m, cfg.min_translation_step_m, cfg.min_translation_step_m;
  // Gene scale used for the nearest-candidate distance.
  const Genome cand_scale = robust_spread(cand).cwiseMax(floor);
  auto nearest = [&](const Genome& g) {
    std::size_t bi = 0;
    double bd = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < nc; ++i) {
      const double d = ((cand[i] - g).array() / cand_scale.array()).matrix().squaredNorm();
      if (d < bd) {
        bd = d;
        bi = i;
      }
    }
    return bi;
  };

  // Initial population: the best `population` candidates (all of them when fewer).
  std::vector<std::size_t> order(nc);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return res.candidate_fitness[a] < res.candidate_fitness[b];
  });
  const std::size_t pop_n = std::max<std::size_t>(cfg.population, 2);
  std::vector<Genome> pop;
  std::vector<double> fit;
  Rng rng(cfg.seed);
  for (std::size_t k = 0; k < std::min(pop_n, nc); ++k) {
    pop.push_back(cand[order[k]]);
    fit.push_back(res.candidate_fitness[order[k]]);
  }
  while (pop.size() < pop_n) {  // fewer candidates than slots: perturbed copies
    const std::size_t k = rng.index(std::min(pop_n, nc));
    Genome g = cand[order[k]];
    for (int j = 0; j < 6; ++j) g[j] += rng.normal() * std::max(cand_scale[j], 10.0 * floor[j]);
    if (!cfg.search_neighbourhood) g = cand[nearest(g)];
    pop.push_back(g);
    fit.push_back(fitness(decode(g)));
    ++res.evaluations;
  }

  auto best_of = [&]() {
    return static_cast<std::size_t>(std::min_element(fit.begin(), fit.end()) - fit.begin());
  };
  double best = fit[best_of()];
  int stall = 0;
  std::vector<Genome> next;
  std::vector<double> next_fit;
  const std::size_t elite = std::min(cfg.elite, pop_n);
  for (int gen = 0; gen < cfg.generations && stall < cfg.stall_generations; ++gen) {
    res.generations = gen + 1;
    // Population spread (standard deviation per gene) drives the mutation scale.
    Genome mean = Genome::Zero(), var = Genome::Zero();
    for (const Genome& g : pop) mean += g;
    mean /= static_cast<double>(pop.size());
    for (const Genome& g : pop) var += (g - mean).cwiseAbs2();
    const Genome sigma =
        (cfg.mutation_scale * (var / static_cast<double>(pop.size())).cwiseSqrt()).cwiseMax(floor);

    std::vector<std::size_t> rank(pop.size());
    std::iota(rank.begin(), rank.end(), std::size_t{0});
    std::stable_sort(rank.begin(), rank.end(),
                     [&](std::size_t a, std::size_t b) { return fit[a] < fit[b]; });
    next.clear();
    next_fit.clear();
    for (std::size_t e = 0; e < elite; ++e) {
      next.push_back(pop[rank[e]]);
      next_fit.push_back(fit[rank[e]]);
    }
    auto tournament = [&]() {
      std::size_t w = rng.index(pop.size());
      for (std::size_t k = 1; k < cfg.tournament; ++k) {
        const std::size_t c = rng.index(pop.size());
        if (fit[c] < fit[w]) w = c;
      }
      return w;
    };
    while (next.size() < pop_n) {
      const Genome& p1 = pop[tournament()];
      const Genome& p2 = pop[tournament()];
      Genome child = p1;
      if (rng.uniform() < cfg.crossover_rate) {
        for (int j = 0; j < 6; ++j) child[j] = p1[j] + rng.uniform(-0.25, 1.25) * (p2[j] - p1[j]);
      }
      if (rng.uniform() < cfg.mutation_rate) {
        for (int j = 0; j < 6; ++j) child[j] += rng.normal() * sigma[j];
      }
      double f;
      if (!cfg.search_neighbourhood) {
        const std::size_t ci = nearest(child);
        child = cand[ci];
        f = res.candidate_fitness[ci];
      } else {
        f = fitness(decode(child));
        ++res.evaluations;
      }
      next.push_back(child);
      next_fit.push_back(f);
    }
    pop.swap(next);
    fit.swap(next_fit);
    const double b = fit[best_of()];
    if (b < best - cfg.stall_tolerance * std::abs(best)) {
      best = b;
      stall = 0;
    } else {
      ++stall;
    }
  }
  const std::size_t bi = best_of();
  res.best_fitness = fit[bi];
  res.nearest_candidate = nearest(pop[bi]);
  // Set-only: the candidate itself (not its genome round trip through exp/log).
  res.best = cfg.search_neighbourhood ? decode(pop[bi]) : candidates[res.nearest_candidate];
  return res;
}

}  // namespace radreg
