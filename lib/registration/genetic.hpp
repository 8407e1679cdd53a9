// Genetic algorithm choosing the rigid bias from the set of per-track coarse biases (paper §2.1
// step 5).
//
// Fitness (lower is better), over the pairs of all tracks (a strided subsample of ≤ max_pairs):
//   F(R, t) = (1/N) Σ_i min(|m_i − (R·a_i + t)|² / s_i², c²)
// m_i = the radar's measured ENU position, a_i = the synced ADS-B position, s_i = the nominal
// per-axis 1σ of plot i (Prior, range-dependent), c = `cap_sigmas`: a robust (capped) mean of the
// normalised squared residual after applying the candidate bias measured = R·true + t. A
// candidate fitted to one straight track and wrong elsewhere scores badly; misassociated pairs
// cost at most c².
//
// Genome: (ω, t) — the rotation vector of R (rad) and t (m). Every candidate is scored; the
// initial population is the best `population` of them. Each generation keeps `elite` individuals
// and breeds the rest by tournament selection, BLX-0.25 blend crossover and Gaussian mutation
// whose per-gene scale follows the population's spread (so the search narrows as it converges).
// `search_neighbourhood = false` snaps every offspring to the nearest candidate (normalised genome
// distance): the GA then searches the set only, as the paper states; `true` (default) also
// searches the neighbourhood of the set. Fixed seed ⇒ same result.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "geo/frames.hpp"
#include "types/bias.hpp"

namespace radreg {

class RigidFitness {
 public:
  RigidFitness() = default;
  /// measured[i], adsb[i]: ENU positions of pair i (m); axis_sigma_m[i]: its nominal per-axis σ.
  RigidFitness(std::span<const Vec3> measured, std::span<const Vec3> adsb,
               std::span<const double> axis_sigma_m, double cap_sigmas = 5.0,
               std::size_t max_pairs = 512);

  /// F(bias), see above; +inf with no pairs.
  double operator()(const RigidBias& bias) const;
  std::size_t size() const { return m_.size(); }

 private:
  std::vector<Vec3> m_, a_;
  std::vector<double> inv_s2_;
  double cap2_ = 25.0;
};

struct GeneticConfig {
  std::size_t population = 24;
  int generations = 30;
  int stall_generations = 5;         ///< stop after this many generations without improvement
  double stall_tolerance = 1e-4;     ///< an improvement is a relative fall of the best by more
  std::size_t elite = 2;
  std::size_t tournament = 3;
  double crossover_rate = 0.8;
  double mutation_rate = 0.5;        ///< probability that a child is mutated
  double mutation_scale = 0.5;       ///< mutation σ per gene = this × population spread
  double min_rotation_step_rad = 2e-6;  ///< floor of the rotation mutation σ
  double min_translation_step_m = 0.5;  ///< floor of the translation mutation σ
  bool search_neighbourhood = true;
  std::uint64_t seed = 1;
};

struct GeneticResult {
  RigidBias best;                          ///< measured = R·true + t
  double best_fitness = 0.0;
  std::size_t nearest_candidate = 0;       ///< the candidate nearest to `best` (genome distance)
  std::vector<double> candidate_fitness;   ///< F of every candidate, in input order
  int generations = 0;
  std::size_t evaluations = 0;
};

/// Needs ≥ 1 candidate (with none, returns the identity bias and +inf fitness).
GeneticResult genetic_select(std::span<const RigidBias> candidates, const RigidFitness& fitness,
                             const GeneticConfig& config);

}  // namespace radreg
