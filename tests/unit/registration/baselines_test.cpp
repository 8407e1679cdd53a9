// Baselines: [6] ML registration without a filter, [7] Kalman registration of a transform H.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>

#include "registration/kalman_h.hpp"
#include "registration/ml_registration.hpp"
#include "synthetic.hpp"

using namespace radreg;

TEST(MlRegistration, PolarOffsetsOfAnOffsetOnlyRadar) {
  synth::Config c;
  c.tracks = 30;
  c.points = 100;
  c.seed = 81;
  c.model = synth::ErrorModel::kPolar;
  c.polar.range_offset_m = 120.0;
  c.polar.azimuth_offset_deg = -0.2;
  c.polar.elevation_offset_deg = 0.15;
  const synth::Data d = synth::make(c);
  const MlRegistration ml = ml_register_polar(d.pairs);
  EXPECT_EQ(ml.bias.model, BiasModel::kPolar);
  EXPECT_EQ(ml.pairs, d.pairs.size());
  const Vec3 truth(120.0, -0.2, 0.15);
  for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(ml.offset[k] - truth[k]), 4.0 * std::sqrt(ml.covariance(k, k))) << k;
  EXPECT_NEAR(ml.noise_sigma[0], 40.0, 2.0);
  EXPECT_NEAR(ml.noise_sigma[1], 0.10, 0.005);
  EXPECT_DOUBLE_EQ(ml.bias.polar.range_gain, 1.0);
}

TEST(MlRegistration, PolarOffsetsMissAGainAndATimeOffset) {
  // The baseline has no gain or time offset: on primary-polar data its range offset absorbs
  // the gain (mean range × 3e-4 ≈ 30 m) — what the joint polar estimator fixes.
  synth::Config c;
  c.tracks = 30;
  c.points = 100;
  c.seed = 82;
  c.model = synth::ErrorModel::kPolar;
  c.polar = synth::primary_polar();
  c.polar.time_offset_s = 0.0;
  const synth::Data d = synth::make(c);
  const MlRegistration ml = ml_register_polar(d.pairs);
  EXPECT_GT(ml.offset[0] - 45.0, 10.0 * std::sqrt(ml.covariance(0, 0)));
}

TEST(MlRegistration, CartesianOffsetOfATranslatedRadar) {
  synth::Config c;
  c.tracks = 20;
  c.points = 100;
  c.seed = 83;
  c.rigid.translation_m = Vec3(200, 200, 400);
  c.cartesian_sigma_m = Vec3(50, 100, 100);
  const synth::Data d = synth::make(c);
  const MlRegistration ml = ml_register_cartesian(d.pairs);
  EXPECT_EQ(ml.bias.model, BiasModel::kRigid);
  for (int k = 0; k < 3; ++k)
    EXPECT_LT(std::abs(ml.offset[k] - c.rigid.translation_m[k]), 4.0 * std::sqrt(ml.covariance(k, k))) << k;
  EXPECT_NEAR(ml.noise_sigma[1], 100.0, 5.0);
}

TEST(KalmanH, ConvergesToThePlantedRigidBias) {
  synth::Config c;
  c.tracks = 40;
  c.points = 150;
  c.seed = 84;
  c.rigid = synth::paper_rigid(84);
  c.cartesian_sigma_m = Vec3(80, 80, 80);
  const synth::Data d = synth::make(c);
  // The filter's measurement noise is the nominal accuracy: here a radar specified in metres.
  Prior prior;
  prior.range_sigma_m = 1.0;
  prior.azimuth_sigma_deg = 1e-6;
  prior.elevation_sigma_deg = 1e-6;
  prior.cartesian_sigma_m = 80.0;
  const KalmanHResult r = kalman_h_register(d.pairs, prior);
  EXPECT_GT(r.slices, 150u);
  EXPECT_GT(r.pairs_used, d.pairs.size() * 99 / 100);
  EXPECT_LT(so3::distance_deg(r.bias.rotation, c.rigid.rotation), 0.01);
  EXPECT_LT(synth::max_displacement_m(r.bias, c.rigid, d.pairs), 40.0);
  // The error is consistent with the filter's covariance (nominal noise = true noise here).
  Eigen::Matrix<double, 6, 1> err;
  err.head<3>() = so3::log(c.rigid.rotation * r.bias.rotation.transpose());
  err.tail<3>() = c.rigid.translation_m - r.bias.translation_m;
  EXPECT_LT(err.dot(r.covariance.ldlt().solve(err)), 22.5);  // χ²₆ 99.9 %
  // And the covariance shrank from the prior's (1°, 2 km).
  EXPECT_LT(std::sqrt(r.covariance(3, 3)), 50.0);
}

TEST(KalmanH, SequentialSlicesTrackTheBiasOverTime) {
  // Updating slice by slice: the estimate after half the data is already close, and the
  // covariance only shrinks (no process noise to speak of at this time scale).
  synth::Config c;
  c.tracks = 20;
  c.points = 150;
  c.seed = 85;
  c.rigid = synth::paper_rigid(85);
  const synth::Data d = synth::make(c);
  Prior prior;
  KalmanHRegistration kf(prior);
  std::vector<MatchedPair> sorted = d.pairs;
  std::sort(sorted.begin(), sorted.end(), [](const MatchedPair& a, const MatchedPair& b) { return a.time < b.time; });
  double last_trace = kf.covariance().trace();
  std::size_t i = 0;
  while (i < sorted.size()) {
    std::size_t j = i;
    while (j < sorted.size() && sorted[j].time < sorted[i].time + 4.0) ++j;
    kf.update(sorted[i].time + 4.0, std::span(sorted).subspan(i, j - i));
    const double tr = kf.covariance().trace();
    EXPECT_LE(tr, last_trace * (1.0 + 1e-9));
    last_trace = tr;
    i = j;
  }
  EXPECT_LT(synth::max_displacement_m(kf.bias(), c.rigid, d.pairs), 80.0);
}
