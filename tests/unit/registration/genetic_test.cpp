// The genetic algorithm choosing the rigid bias from the per-track coarse biases (paper §2.1
// step 5), and the rigid pipeline around it.
#include "registration/genetic.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <numeric>
#include <vector>

#include "registration/rigid_estimator.hpp"
#include "synthetic.hpp"

using namespace radreg;

namespace {

struct GaCase {
  synth::Data data;
  std::vector<TrackCandidate> candidates;
  std::vector<RigidBias> biases;
  RigidFitness fitness;
};

// Paper scenario 2-like data: 0.3° rotation, [200, 200, 400] m, σ = [50, 100, 100] m; half the
// tracks straight, whose single-track fits cannot see the rotation about their own line.
GaCase make_setup(std::uint64_t seed, std::size_t tracks = 30) {
  synth::Config c;
  c.tracks = tracks;
  c.points = 150;
  c.seed = seed;
  c.rigid = synth::paper_rigid(seed);
  c.cartesian_sigma_m = Vec3(50, 100, 100);
  GaCase s{synth::make(c), {}, {}, {}};
  const Prior prior;
  const RigidEstimatorConfig cfg;
  s.candidates = rigid_candidates(group_by_track(s.data.pairs, 10), cfg, prior);
  for (const TrackCandidate& t : s.candidates) s.biases.push_back(t.bias);
  std::vector<Vec3> m, a;
  std::vector<double> sig;
  for (const MatchedPair& p : s.data.pairs) {
    m.push_back(polar_to_enu(p.radar));
    a.push_back(p.adsb_enu_m);
    sig.push_back(nominal_axis_sigma_m(prior, p.radar.range_m, p.radar.elevation_deg));
  }
  s.fitness = RigidFitness(m, a, sig, 5.0, 512);
  return s;
}

}  // namespace

TEST(Genetic, PicksTheBestCandidateAndBeatsTheirMean) {
  const GaCase s = make_setup(21);
  ASSERT_EQ(s.candidates.size(), 30u);
  const GeneticResult ga = genetic_select(s.biases, s.fitness, GeneticConfig{});
  ASSERT_EQ(ga.candidate_fitness.size(), s.biases.size());
  const double best = *std::min_element(ga.candidate_fitness.begin(), ga.candidate_fitness.end());
  const double mean = std::accumulate(ga.candidate_fitness.begin(), ga.candidate_fitness.end(), 0.0) /
                      static_cast<double>(ga.candidate_fitness.size());
  // The result is at least as fit as the best candidate (elitism) and far better than average.
  EXPECT_LE(ga.best_fitness, best);
  EXPECT_LT(ga.best_fitness, 0.5 * mean);
  EXPECT_DOUBLE_EQ(ga.best_fitness, s.fitness(ga.best));
  // Close to the planted bias, and closer than the average candidate.
  const RigidBias& truth = s.data.truth.rigid;
  const double disp = synth::max_displacement_m(ga.best, truth, s.data.pairs);
  EXPECT_LT(so3::distance_deg(ga.best.rotation, truth.rotation), 0.03);
  EXPECT_LT(disp, 80.0);
  double mean_disp = 0.0;
  for (const RigidBias& b : s.biases) mean_disp += synth::max_displacement_m(b, truth, s.data.pairs);
  mean_disp /= static_cast<double>(s.biases.size());
  EXPECT_LT(disp, 0.25 * mean_disp);
}

TEST(Genetic, SetOnlyModeReturnsTheFittestCandidate) {
  const GaCase s = make_setup(22);
  GeneticConfig cfg;
  cfg.search_neighbourhood = false;
  const GeneticResult ga = genetic_select(s.biases, s.fitness, cfg);
  const auto it = std::min_element(ga.candidate_fitness.begin(), ga.candidate_fitness.end());
  const auto argmin = static_cast<std::size_t>(it - ga.candidate_fitness.begin());
  EXPECT_EQ(ga.nearest_candidate, argmin);
  EXPECT_TRUE(ga.best.rotation == s.biases[argmin].rotation);
  EXPECT_TRUE(ga.best.translation_m == s.biases[argmin].translation_m);
  EXPECT_DOUBLE_EQ(ga.best_fitness, *it);
  // Searching the neighbourhood can only do better.
  const GeneticResult nb = genetic_select(s.biases, s.fitness, GeneticConfig{});
  EXPECT_LE(nb.best_fitness, ga.best_fitness);
}

TEST(Genetic, FixedSeedSameResult) {
  const GaCase s = make_setup(23, 12);
  GeneticConfig cfg;
  cfg.seed = 99;
  const GeneticResult a = genetic_select(s.biases, s.fitness, cfg);
  const GeneticResult b = genetic_select(s.biases, s.fitness, cfg);
  EXPECT_TRUE(a.best.rotation == b.best.rotation);
  EXPECT_TRUE(a.best.translation_m == b.best.translation_m);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.generations, b.generations);
}

TEST(Genetic, FitnessIsRobustToMisassociatedPairs) {
  // The capped fitness of the truth barely changes when 10 % of the pairs are garbage, while a
  // plain mean squared residual would explode.
  const GaCase s = make_setup(24, 10);
  const Prior prior;
  std::vector<Vec3> m, a;
  std::vector<double> sig;
  Rng rng(5);
  for (std::size_t i = 0; i < s.data.pairs.size(); ++i) {
    const MatchedPair& p = s.data.pairs[i];
    Vec3 x = polar_to_enu(p.radar);
    if (i % 10 == 0) x += Vec3(rng.normal(), rng.normal(), 0.0) * 20e3;
    m.push_back(x);
    a.push_back(p.adsb_enu_m);
    sig.push_back(nominal_axis_sigma_m(prior, p.radar.range_m, p.radar.elevation_deg));
  }
  const RigidFitness dirty(m, a, sig, 5.0, 0);
  const double clean_f = s.fitness(s.data.truth.rigid), dirty_f = dirty(s.data.truth.rigid);
  EXPECT_LT(dirty_f, clean_f + 0.1 * 25.0 + 0.05);  // at most the cap c² = 25 per garbage pair
  EXPECT_LT(dirty(s.data.truth.rigid), dirty(RigidBias{}));
}

TEST(RigidEstimator, PipelineRecoversPaperScenario2Bias) {
  synth::Config c;
  c.tracks = 40;
  c.points = 150;
  c.seed = 31;
  c.rigid = synth::paper_rigid(31);
  c.cartesian_sigma_m = Vec3(50, 100, 100);
  const synth::Data d = synth::make(c);
  const Prior prior;
  RigidEstimatorConfig cfg;
  const RigidFit fit = fit_rigid_bias(d.pairs, cfg, prior);
  ASSERT_TRUE(fit.valid);
  EXPECT_EQ(fit.tracks_used, 40u);
  // The GA's choice (the paper's result) and the ML refit of it.
  EXPECT_LT(synth::max_displacement_m(fit.ga_bias, c.rigid, d.pairs), 80.0);
  const double disp = synth::max_displacement_m(fit.bias, c.rigid, d.pairs);
  EXPECT_LT(disp, 25.0);
  EXPECT_LT(so3::distance_deg(fit.bias.rotation, c.rigid.rotation), 0.005);
  // Estimated noise ≈ the planted σ.
  EXPECT_NEAR(fit.noise_sigma_m.x(), 50.0, 3.0);
  EXPECT_NEAR(fit.noise_sigma_m.y(), 100.0, 6.0);
  EXPECT_NEAR(fit.noise_sigma_m.z(), 100.0, 6.0);
  // The error is consistent with the reported covariance: (δω, δt) with R = exp(δω)·R̂.
  Eigen::Matrix<double, 6, 1> err;
  err.head<3>() = so3::log(c.rigid.rotation * fit.bias.rotation.transpose());
  err.tail<3>() = c.rigid.translation_m - fit.bias.translation_m;
  const double nis = err.dot(fit.covariance.ldlt().solve(err));
  EXPECT_LT(nis, 22.5);  // χ²₆ 99.9 %
  // Covariance ⪰ CRLB.
  const Eigen::SelfAdjointEigenSolver<RigidMatrix> es(fit.covariance - fit.crlb);
  EXPECT_GT(es.eigenvalues().minCoeff(), -1e-9 * fit.crlb.norm());
  // Without the refit the result is the GA's choice.
  cfg.refine = false;
  const RigidFit paper = fit_rigid_bias(d.pairs, cfg, prior);
  EXPECT_TRUE(paper.bias.rotation == paper.ga_bias.rotation);
  EXPECT_EQ(paper.refine_iterations, 0);
}
