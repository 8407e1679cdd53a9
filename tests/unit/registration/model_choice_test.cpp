// Model choice on held-back data, and the single entry point estimate_bias.
#include "registration/model_choice.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstring>

#include "registration/registration.hpp"
#include "synthetic.hpp"

using namespace radreg;

namespace {

synth::Data cartesian_data(std::uint64_t seed, std::size_t tracks = 40) {
  synth::Config c;
  c.tracks = tracks;
  c.points = 150;
  c.seed = seed;
  c.rigid = synth::paper_rigid(seed);  // paper scenario 2: 0.3°, [200, 200, 400] m
  c.cartesian_sigma_m = Vec3(50, 100, 100);
  return synth::make(c);
}

synth::Data polar_data(std::uint64_t seed, std::size_t tracks = 40) {
  synth::Config c;
  c.tracks = tracks;
  c.points = 150;
  c.seed = seed;
  c.model = synth::ErrorModel::kPolar;
  c.polar = synth::primary_polar();
  return synth::make(c);
}

}  // namespace

TEST(ModelChoice, PicksRigidForCartesianModelData) {
  for (std::uint64_t seed : {41u, 42u, 43u}) {
    const synth::Data d = cartesian_data(seed);
    const ModelChoice mc = choose_model(d.pairs, ModelChoiceConfig{}, RigidEstimatorConfig{},
                                        PolarEstimatorConfig{}, Prior{});
    EXPECT_EQ(mc.chosen, BiasModel::kRigid) << seed;
    EXPECT_LT(mc.scores.rigid, mc.scores.polar);
    EXPECT_LT(mc.scores.polar, mc.scores.none);
    EXPECT_EQ(mc.split_used, HoldoutSplit::kEveryKthTrack);
    EXPECT_EQ(mc.heldout_tracks, 10u);  // every 4th of 40
    EXPECT_EQ(mc.train_tracks, 30u);
    EXPECT_EQ(mc.train_pairs + mc.heldout_pairs, d.pairs.size());
    EXPECT_EQ(mc.all_candidates.size(), 40u);
    EXPECT_EQ(mc.rigid.tracks_used, 30u);  // the fit saw the training tracks only
  }
}

TEST(ModelChoice, PicksPolarForPolarModelData) {
  for (std::uint64_t seed : {51u, 52u, 53u}) {
    const synth::Data d = polar_data(seed);
    const ModelChoice mc = choose_model(d.pairs, ModelChoiceConfig{}, RigidEstimatorConfig{},
                                        PolarEstimatorConfig{}, Prior{});
    EXPECT_EQ(mc.chosen, BiasModel::kPolar) << seed;
    EXPECT_LT(mc.scores.polar, mc.scores.rigid);
    EXPECT_LT(mc.scores.rigid, mc.scores.none);
  }
}

TEST(ModelChoice, NoBiasChoosesNoneOrAHarmlessFit) {
  // Unbiased radar: no model should look much better than leaving the data alone.
  synth::Config c;
  c.tracks = 30;
  c.points = 120;
  c.seed = 61;
  c.model = synth::ErrorModel::kPolar;  // PolarBias{} = none
  const synth::Data d = synth::make(c);
  const ModelChoice mc = choose_model(d.pairs, ModelChoiceConfig{}, RigidEstimatorConfig{},
                                      PolarEstimatorConfig{}, Prior{});
  const double best = std::min({mc.scores.none, mc.scores.rigid, mc.scores.polar});
  EXPECT_LT(mc.scores.none, best * 1.01);
}

TEST(ModelChoice, FallsBackToTimeSplitWithOneTrack) {
  const synth::Data d = polar_data(62, 1);
  const ModelChoice mc = choose_model(d.pairs, ModelChoiceConfig{}, RigidEstimatorConfig{},
                                      PolarEstimatorConfig{}, Prior{});
  EXPECT_EQ(mc.split_used, HoldoutSplit::kTimeTail);
  EXPECT_GT(mc.heldout_pairs, 0u);
  EXPECT_GT(mc.train_pairs, 2 * mc.heldout_pairs);
  EXPECT_TRUE(mc.all_candidates.empty());
}

TEST(EstimateBias, EndToEndCartesian) {
  const synth::Data d = cartesian_data(71);
  const Prior prior;
  const BiasReport r = estimate_bias(d.pairs, RegistrationConfig{}, prior);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.chosen, BiasModel::kRigid);
  EXPECT_EQ(r.bias.model, BiasModel::kRigid);
  EXPECT_TRUE(r.rigid_refit);
  EXPECT_EQ(r.rigid.pairs_used, d.pairs.size());
  EXPECT_EQ(r.tracks_used, 40u);
  EXPECT_EQ(r.pairs_used, d.pairs.size());
  // Close to the truth.
  EXPECT_LT(so3::distance_deg(r.bias.rigid.rotation, d.truth.rigid.rotation), 0.005);
  EXPECT_LT(synth::max_displacement_m(r.bias.rigid, d.truth.rigid, d.pairs), 25.0);
  // Residuals: the systematic part is gone; what remains is the noise (√(50² + 100² + 100²)).
  EXPECT_GT(r.before.enu_rms_m, 500.0);
  EXPECT_LT(r.after.enu_rms_m, 160.0);
  EXPECT_LT(std::abs(r.after.range_mean_m), 5.0);
  EXPECT_LT(r.after.azimuth_mae_deg, r.before.azimuth_mae_deg);
  // Covariance of the chosen model, not below its CRLB.
  ASSERT_EQ(r.covariance.rows(), 6);
  ASSERT_EQ(r.crlb.rows(), 6);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(r.covariance - r.crlb);
  EXPECT_GT(es.eigenvalues().minCoeff(), -1e-9 * r.crlb.norm());
  // Both fits are reported: the polar one on the training part.
  EXPECT_TRUE(r.polar.valid);
  EXPECT_FALSE(r.polar_refit);
  EXPECT_EQ(r.polar.pairs_used, r.train_pairs);
}

TEST(EstimateBias, EndToEndPolar) {
  const synth::Data d = polar_data(72);
  const BiasReport r = estimate_bias(d.pairs, RegistrationConfig{}, Prior{});
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.chosen, BiasModel::kPolar);
  EXPECT_TRUE(r.polar_refit);
  EXPECT_EQ(r.polar.pairs_used, d.pairs.size());
  ASSERT_EQ(r.covariance.rows(), 5);
  const PolarBias& b = r.bias.polar;
  const PolarBias t = synth::primary_polar();
  EXPECT_NEAR(b.range_offset_m, t.range_offset_m, 4.0 * std::sqrt(r.covariance(kRangeOffset, kRangeOffset)));
  EXPECT_NEAR(b.range_gain, t.range_gain, 4.0 * std::sqrt(r.covariance(kRangeGain, kRangeGain)));
  EXPECT_NEAR(b.azimuth_offset_deg, t.azimuth_offset_deg, 4.0 * std::sqrt(r.covariance(kAzimuthOffset, kAzimuthOffset)));
  EXPECT_NEAR(b.elevation_offset_deg, t.elevation_offset_deg, 4.0 * std::sqrt(r.covariance(kElevationOffset, kElevationOffset)));
  EXPECT_NEAR(b.time_offset_s, t.time_offset_s, 4.0 * std::sqrt(r.covariance(kTimeOffset, kTimeOffset)));
  // Residual means vanish; MAE falls to the noise level (σ·√(2/π): 32 m, 0.08°, 0.12°).
  EXPECT_GT(r.before.azimuth_mae_deg, 0.15);
  EXPECT_LT(r.after.azimuth_mae_deg, 0.09);
  EXPECT_LT(r.after.elevation_mae_deg, 0.13);
  EXPECT_LT(r.after.range_mae_m, 36.0);
  EXPECT_LT(std::abs(r.after.azimuth_mean_deg), 0.01);
  EXPECT_LT(std::abs(r.after.elevation_mean_deg), 0.01);
}

TEST(EstimateBias, FixedSeedSameResult) {
  const synth::Data d = cartesian_data(73, 20);
  const RegistrationConfig cfg;
  const BiasReport a = estimate_bias(d.pairs, cfg, Prior{});
  const BiasReport b = estimate_bias(d.pairs, cfg, Prior{});
  ASSERT_TRUE(a.valid);
  EXPECT_EQ(a.chosen, b.chosen);
  EXPECT_EQ(std::memcmp(a.bias.rigid.rotation.data(), b.bias.rigid.rotation.data(), 9 * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.bias.rigid.translation_m.data(), b.bias.rigid.translation_m.data(), 3 * sizeof(double)), 0);
  EXPECT_EQ(a.rigid.ga_fitness, b.rigid.ga_fitness);
  EXPECT_EQ(a.scores.rigid, b.scores.rigid);
  EXPECT_EQ(a.polar.bias.azimuth_offset_deg, b.polar.bias.azimuth_offset_deg);
}

TEST(EstimateBias, TooFewPairsGivesNoEstimate) {
  const synth::Data d = polar_data(74, 1);
  const std::span<const MatchedPair> few(d.pairs.data(), 20);
  const BiasReport r = estimate_bias(few, RegistrationConfig{}, Prior{});
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.bias.model, BiasModel::kNone);
  EXPECT_EQ(r.pairs_used, 20u);
}
